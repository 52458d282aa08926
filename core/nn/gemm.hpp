#pragma once
// The three dense products of a minibatch pass — forward W·A, weight gradient Δ·Aᵀ and input
// gradient Wᵀ·Δ — and the rollout's matrix–vector products, by SIMD kernels chosen once at
// run time for the CPU (AVX-512 where it has it, AVX2 + FMA otherwise, a scalar loop on
// anything else). Every output element is one fused multiply–add chain over the depth in
// order, whatever the kernel (core/nn/gemm_kernels.hpp), so the choice changes no bit: the
// same binary gives the same floats on every x86-64 machine, and tests/test_gemm.cpp holds
// each kernel set to a plain loop bit for bit.
#include <Eigen/Dense>
#include <vector>

namespace otec {

using ConstMatrixRefF = Eigen::Ref<const Eigen::MatrixXf>;
using MatrixRefF = Eigen::Ref<Eigen::MatrixXf>;

// Which kernel set computes the products. `automatic`: the fastest the CPU has, unless the
// environment variable OTEC_GEMM_KERNELS names one (scalar, avx2, avx512).
enum class GemmPath { automatic, scalar, avx2, avx512 };

// Whether this CPU (and build) can run the set.
bool gemm_path_supported(GemmPath path);
// The set `automatic` resolves to, chosen once per process; InputError when
// OTEC_GEMM_KERNELS names an unknown set or one this CPU cannot run.
GemmPath automatic_gemm_path();
const char* gemm_path_name(GemmPath path);

// Room for transposed operands, allocated once: rows × cols floats each.
struct GemmScratch {
  GemmScratch(Eigen::Index rows, Eigen::Index cols)
      : rhs_transposed(static_cast<std::size_t>(rows * cols)), product_transposed(rhs_transposed.size()) {}
  std::vector<float> rhs_transposed, product_transposed;
};

// What product() does to each result after the sum, in the kernel's last write instead of
// extra passes: adds bias[row], then clamps at zero as max(0, x).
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

// c = a·b, then the epilogue. With `scratch` (k × n floats), a result of few rows is computed
// along its columns (the actor's 3-row head); without, along its rows: the same floats.
void product(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF c, const RowEpilogue& epilogue = {},
             GemmScratch* scratch = nullptr, GemmPath path = GemmPath::automatic);

// c += a·bᵀ (each element c + Σ).
void product_add_transposed_rhs(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF c,
                                GemmPath path = GemmPath::automatic);

// c = a·bᵀ, without reading c.
void product_transposed_rhs(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF c,
                            GemmPath path = GemmPath::automatic);

// c = aᵀ·b, then the gate. Computed as (bᵀ·a)ᵀ, so that the kernel reads a (a weight matrix)
// in place and only the smaller b and c are transposed (`scratch`: b.rows() × b.cols() floats
// each), or, for a short depth, with a transposed; too small a scratch: along c's rows.
void product_transposed_lhs(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF c, GemmScratch& scratch,
                            const ReluGate& gate = {}, GemmPath path = GemmPath::automatic);

}  // namespace otec
