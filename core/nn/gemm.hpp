#pragma once
// The three dense products of a minibatch pass — forward W·A, weight gradient Δ·Aᵀ and input
// gradient Wᵀ·Δ — computed by AVX-512 micro-kernels that read the operands where they lie
// (no packing) and sum every output element in exactly the order Eigen 3.4's blocked GEMM does:
// the same depth blocks (Eigen's own blocking sizes), one fused multiply-add chain per block,
// and, for the row panel Eigen's kernel handles one packet at a time, the same two interleaved
// accumulators. The results are bit-identical to the Eigen expressions named below (the tests
// compare them bit for bit), so no CSV changes; only the time does. Shapes the kernels do not
// cover, and builds without AVX-512, evaluate the Eigen expression itself.
#include <Eigen/Dense>
#include <vector>

namespace otec {

using ConstMatrixRefF = Eigen::Ref<const Eigen::MatrixXf>;
using MatrixRefF = Eigen::Ref<Eigen::MatrixXf>;

// Room for the transposed operands of product_transposed_lhs, allocated once.
struct GemmScratch {
  GemmScratch(Eigen::Index rows, Eigen::Index cols)
      : rhs_transposed(static_cast<std::size_t>(rows * cols)), product_transposed(rhs_transposed.size()) {}
  std::vector<float> rhs_transposed, product_transposed;
};

// What product() does to each result after the sum, in the kernel's last write instead of
// extra passes: adds bias[row] (c.colwise() += bias), then clamps at zero (c = c.cwiseMax(0)).
struct RowEpilogue {
  const float* bias = nullptr;
  bool relu = false;
};

// Where product_transposed_lhs keeps its result: only where `active` (laid out as c, column
// stride `stride`) is positive — the ReLU derivative, (active > 0).select(c, 0).
struct ReluGate {
  const float* active = nullptr;
  Eigen::Index stride = 0;
};

// c = a·b, as c.noalias() = a * b, then the epilogue.
void product(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF c, const RowEpilogue& epilogue = {});

// c += a·bᵀ, as c.noalias() += a * b.transpose().
void product_add_transposed_rhs(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF c);

// c = a·bᵀ with the floats of c.setZero(); c.noalias() += a * b.transpose() — without
// reading c, so a gradient need not be zeroed before it is written.
void product_transposed_rhs(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF c);

// c = aᵀ·b, as c.noalias() = a.transpose() * b. Computed as (bᵀ·a)ᵀ, so that the kernel
// again reads a (a weight matrix) in place and only the smaller b and c are transposed;
// `scratch` needs b.rows() × b.cols() floats.
void product_transposed_lhs(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF c, GemmScratch& scratch,
                            const ReluGate& gate = {});

// Whether this build has the kernels (AVX-512); without them every call is Eigen's.
bool gemm_kernels_available();

}  // namespace otec
