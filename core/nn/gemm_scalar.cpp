// The GEMM kernels one element at a time: the same loops with a one-lane "vector". What a
// CPU without AVX2 and FMA runs (and any other architecture), and the floats of the other sets.
#include "core/nn/gemm_kernels.hpp"
#include "core/nn/gemm_tiles.hpp"

namespace otec::gemm {
namespace {

struct Scalar {
  using V = float;
  static constexpr Index kLanes = 1;
  static constexpr int kPackets = 4, kColumns = 2, kTallPackets = 4;
  static V zero() { return 0.0F; }
  static V load(const float* p) { return *p; }
  static V load_first(const float* p, Index /*n*/) { return *p; }  // n is 1: a one-lane tile is whole
  static void store(float* p, V v) { *p = v; }
  static void store_first(float* p, V v, Index /*n*/) { *p = v; }
  static V broadcast(float x) { return x; }
  static V fma(V a, V b, V c) { return __builtin_fmaf(a, b, c); }
  static V add(V a, V b) { return a + b; }
  static V sub(V a, V b) { return a - b; }
  static V mul(V a, V b) { return a * b; }
  static V div(V a, V b) { return a / b; }
  static V sqrt(V a) { return __builtin_sqrtf(a); }
  static V relu(V v) { return 0.0F > v ? 0.0F : v; }
  static V gated(V v, V g) { return g > 0.0F ? v : 0.0F; }
};

void transpose(const Transpose& t) { transpose_elements(t, 0, 0); }

}  // namespace

Kernels scalar_kernels() { return {"scalar", &multiply<Scalar>, &transpose, &adam<Scalar>}; }

}  // namespace otec::gemm
