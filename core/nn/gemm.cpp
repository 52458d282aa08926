#include "core/nn/gemm.hpp"

#include <cstdlib>
#include <string>

#include "core/common/errors.hpp"
#include "core/nn/simd_kernels.hpp"

namespace otec {

namespace {

using Index = Eigen::Index;

// Below this many rows a result is computed along its columns when it has more of them: a
// 3-row head would fill 3 of a vector's 8 or 16 lanes.
constexpr Index kFewRows = 8;

bool cpu_runs(GemmPath path) {
#if defined(__x86_64__)
  switch (path) {
    case GemmPath::avx2:
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case GemmPath::avx512:
      return __builtin_cpu_supports("avx512f");
    default:
      return true;
  }
#else
  return path == GemmPath::scalar || path == GemmPath::automatic;
#endif
}

GemmPath choose_path() {
  const char* named = std::getenv("OTEC_GEMM_KERNELS");
  if (named == nullptr || std::string(named).empty() || std::string(named) == "auto") {
    for (const GemmPath path : {GemmPath::avx512, GemmPath::avx2}) {
      if (cpu_runs(path)) return path;
    }
    return GemmPath::scalar;
  }
  for (const GemmPath path : {GemmPath::scalar, GemmPath::avx2, GemmPath::avx512}) {
    if (std::string(named) != gemm_path_name(path)) continue;
    if (!cpu_runs(path)) throw InputError(std::string("OTEC_GEMM_KERNELS=") + named + ": this CPU cannot run it");
    return path;
  }
  throw InputError(std::string("OTEC_GEMM_KERNELS=") + named + ": not one of auto, scalar, avx2, avx512");
}

// d = sᵀ for s rows × cols (column stride lds), d column stride ldd, gated as d.
void transpose(const gemm::Kernels& k, const float* s, Index rows, Index cols, Index lds, float* d, Index ldd,
               const float* gate = nullptr) {
  k.transpose({s, rows, cols, lds, d, ldd, gate});
}

// c (+)= a·bᵀ: along c's rows, or for a result of few rows along its columns, b's rows.
void transposed_rhs(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF& c, bool accumulate, GemmPath path) {
  gemm::Multiply m;
  m.depth = a.cols();
  m.c = c.data();
  m.accumulate = accumulate;
  if (a.rows() < kFewRows && b.rows() > a.rows()) {
    // cᵀ(j, i) = Σ_l b(j, l)·a(i, l)
    m.rows = b.rows(), m.cols = a.rows();
    m.a = b.data(), m.a_depth = b.outerStride();
    m.b = a.data(), m.b_depth = a.outerStride(), m.b_col = 1;
    m.c_row = c.outerStride(), m.c_col = 1;
  } else {
    m.rows = a.rows(), m.cols = b.rows();
    m.a = a.data(), m.a_depth = a.outerStride();
    m.b = b.data(), m.b_depth = b.outerStride(), m.b_col = 1;
    m.c_row = 1, m.c_col = c.outerStride();
  }
  simd_kernels(path).multiply(m);
}

}  // namespace

namespace {

const gemm::Kernels& kernels_of(GemmPath path) {
  static const gemm::Kernels scalar = gemm::scalar_kernels(), avx2 = gemm::avx2_kernels(),
                             avx512 = gemm::avx512_kernels();
  switch (path) {
    case GemmPath::avx512:
      return avx512;
    case GemmPath::avx2:
      return avx2;
    default:
      return scalar;
  }
}

}  // namespace

const gemm::Kernels& simd_kernels(GemmPath path) {
  if (path == GemmPath::automatic) {
    // Chosen and checked once: every product of the training loop asks for this one.
    static const gemm::Kernels& chosen = kernels_of(automatic_gemm_path());
    return chosen;
  }
  if (!cpu_runs(path))
    throw InputError(std::string("SIMD kernels ") + gemm_path_name(path) + ": this CPU cannot run them");
  return kernels_of(path);
}

bool gemm_path_supported(GemmPath path) { return cpu_runs(path); }

GemmPath automatic_gemm_path() {
  static const GemmPath chosen = choose_path();
  return chosen;
}

const char* gemm_path_name(GemmPath path) {
  switch (path) {
    case GemmPath::scalar:
      return "scalar";
    case GemmPath::avx2:
      return "avx2";
    case GemmPath::avx512:
      return "avx512";
    default:
      return "automatic";
  }
}

void product(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF c, const RowEpilogue& epilogue,
             GemmScratch* scratch, GemmPath path) {
  const gemm::Kernels& k = simd_kernels(path);
  const Index rows = a.rows(), depth = a.cols(), cols = b.cols();
  gemm::Multiply m;
  m.depth = depth;
  m.c = c.data();
  m.relu = epilogue.relu;
  if (rows < kFewRows && cols > rows && scratch != nullptr &&
      scratch->rhs_transposed.size() >= static_cast<std::size_t>(cols * depth)) {
    // cᵀ(j, i) = Σ_l bᵀ(j, l)·a(i, l), with bᵀ made contiguous along j.
    float* bt = scratch->rhs_transposed.data();
    transpose(k, b.data(), depth, cols, b.outerStride(), bt, cols);
    m.rows = cols, m.cols = rows;
    m.a = bt, m.a_depth = cols;
    m.b = a.data(), m.b_depth = a.outerStride(), m.b_col = 1;
    m.c_row = c.outerStride(), m.c_col = 1;
    m.col_bias = epilogue.bias;
  } else {
    m.rows = rows, m.cols = cols;
    m.a = a.data(), m.a_depth = a.outerStride();
    m.b = b.data(), m.b_depth = 1, m.b_col = b.outerStride();
    m.c_row = 1, m.c_col = c.outerStride();
    m.row_bias = epilogue.bias;
  }
  k.multiply(m);
}

void product_add_transposed_rhs(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF c, GemmPath path) {
  transposed_rhs(a, b, c, true, path);
}

void product_transposed_rhs(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF c, GemmPath path) {
  transposed_rhs(a, b, c, false, path);
}

void product_transposed_lhs(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF c, GemmScratch& scratch,
                            const ReluGate& gate, GemmPath path) {
  const gemm::Kernels& k = simd_kernels(path);
  const Index rows = a.cols(), cols = b.cols(), depth = a.rows();
  gemm::Multiply m;
  m.depth = depth;
  m.gate = gate.active;
  const auto fits = [&](const std::vector<float>& room, Index floats) {
    return room.size() >= static_cast<std::size_t>(floats);
  };
  if (rows * depth <= cols * (depth + rows) && fits(scratch.rhs_transposed, rows * depth)) {
    // A short depth (the heads' 3 and 1 rows): aᵀ costs less to make than bᵀ and cᵀ, and c
    // is then computed where it lies.
    float* at = scratch.rhs_transposed.data();
    transpose(k, a.data(), depth, rows, a.outerStride(), at, rows);
    m.rows = rows, m.cols = cols;
    m.a = at, m.a_depth = rows;
    m.b = b.data(), m.b_depth = 1, m.b_col = b.outerStride();
    m.c = c.data(), m.c_row = 1, m.c_col = c.outerStride();
    m.gate_row = 1, m.gate_col = gate.stride;
    k.multiply(m);
    return;
  }
  if (!fits(scratch.rhs_transposed, cols * depth)) {
    // No room to transpose: one element at a time, a read across its columns.
    m.rows = rows, m.cols = cols;
    m.a = a.data(), m.a_row = a.outerStride(), m.a_depth = 1;
    m.b = b.data(), m.b_depth = 1, m.b_col = b.outerStride();
    m.c = c.data(), m.c_row = 1, m.c_col = c.outerStride();
    m.gate_row = 1, m.gate_col = gate.stride;
    simd_kernels(GemmPath::scalar).multiply(m);
    return;
  }
  // cᵀ(j, i) = Σ_l bᵀ(j, l)·a(l, i): the lanes run along b's columns and a is read in place.
  float* bt = scratch.rhs_transposed.data();
  transpose(k, b.data(), depth, cols, b.outerStride(), bt, cols);
  m.rows = cols, m.cols = rows;
  m.a = bt, m.a_depth = cols;
  m.b = a.data(), m.b_depth = 1, m.b_col = a.outerStride();
  if (fits(scratch.product_transposed, cols * rows) && (gate.active == nullptr || gate.stride == c.outerStride())) {
    float* ct = scratch.product_transposed.data();
    m.c = ct, m.c_row = 1, m.c_col = cols;
    m.gate = nullptr;
    k.multiply(m);
    transpose(k, ct, cols, rows, cols, c.data(), c.outerStride(), gate.active);
    return;
  }
  m.c = c.data(), m.c_row = c.outerStride(), m.c_col = 1;  // cᵀ written straight into c
  m.gate_row = gate.stride, m.gate_col = 1;
  k.multiply(m);
}

}  // namespace otec
