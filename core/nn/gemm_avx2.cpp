// The GEMM kernels for AVX2 + FMA: 8 lanes, 16 registers. Compiled with -mavx2 -mfma whatever
// the build's level, and called only where the CPU has both (core/nn/gemm.cpp).
#include "core/nn/gemm_kernels.hpp"

#if defined(__x86_64__)
#include <immintrin.h>

#include "core/nn/gemm_tiles.hpp"

namespace otec::gemm {
namespace {

struct Avx2 {
  using V = __m256;
  static constexpr Index kLanes = 8;
  // 2 × 6 = 12 accumulators, 2 column loads and a broadcast; 8 chains for a vector.
  static constexpr int kPackets = 2, kColumns = 6, kTallPackets = 8;
  // Lane r is loaded or stored when its mask's sign bit is set: r < n.
  static __m256i first(Index n) {
    return _mm256_cmpgt_epi32(_mm256_set1_epi32(static_cast<int>(n)), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
  }
  static V zero() { return _mm256_setzero_ps(); }
  static V load(const float* p) { return _mm256_loadu_ps(p); }
  static V load_first(const float* p, Index n) { return _mm256_maskload_ps(p, first(n)); }
  static void store(float* p, V v) { _mm256_storeu_ps(p, v); }
  static void store_first(float* p, V v, Index n) { _mm256_maskstore_ps(p, first(n), v); }
  static V broadcast(float x) { return _mm256_set1_ps(x); }
  static V fma(V a, V b, V c) { return _mm256_fmadd_ps(a, b, c); }
  static V add(V a, V b) { return _mm256_add_ps(a, b); }
  static V sub(V a, V b) { return _mm256_sub_ps(a, b); }
  static V mul(V a, V b) { return _mm256_mul_ps(a, b); }
  static V div(V a, V b) { return _mm256_div_ps(a, b); }
  static V sqrt(V a) { return _mm256_sqrt_ps(a); }
  static V relu(V v) { return _mm256_max_ps(_mm256_setzero_ps(), v); }
  static V gated(V v, V g) { return _mm256_and_ps(_mm256_cmp_ps(g, _mm256_setzero_ps(), _CMP_GT_OQ), v); }
};

// Columns [j, j + 8) of rows [i, i + 8) of s become rows of d, gated as d.
void transpose8(const float* s, Index lds, float* d, Index ldd, const float* gate) {
  __m256 r[8], t[8];
  for (int i = 0; i < 8; ++i) r[i] = _mm256_loadu_ps(s + i * lds);
  for (int i = 0; i < 8; i += 2) {
    t[i] = _mm256_unpacklo_ps(r[i], r[i + 1]);
    t[i + 1] = _mm256_unpackhi_ps(r[i], r[i + 1]);
  }
  for (int i = 0; i < 8; i += 4) {
    r[i] = _mm256_shuffle_ps(t[i], t[i + 2], 0x44);
    r[i + 1] = _mm256_shuffle_ps(t[i], t[i + 2], 0xEE);
    r[i + 2] = _mm256_shuffle_ps(t[i + 1], t[i + 3], 0x44);
    r[i + 3] = _mm256_shuffle_ps(t[i + 1], t[i + 3], 0xEE);
  }
  for (int i = 0; i < 4; ++i) {
    t[i] = _mm256_permute2f128_ps(r[i], r[4 + i], 0x20);
    t[4 + i] = _mm256_permute2f128_ps(r[i], r[4 + i], 0x31);
  }
  for (int i = 0; i < 8; ++i) {
    if (gate != nullptr) t[i] = Avx2::gated(t[i], _mm256_loadu_ps(gate + i * ldd));
    _mm256_storeu_ps(d + i * ldd, t[i]);
  }
}

void transpose(const Transpose& t) {
  const Index rows8 = t.rows / 8 * 8, cols8 = t.cols / 8 * 8;
  for (Index j = 0; j < cols8; j += 8)
    for (Index i = 0; i < rows8; i += 8)
      transpose8(t.s + i + j * t.lds, t.lds, t.d + j + i * t.ldd, t.ldd,
                 t.gate == nullptr ? nullptr : t.gate + j + i * t.ldd);
  transpose_elements(t, rows8, cols8);
}

}  // namespace

Kernels avx2_kernels() { return {"avx2", &multiply<Avx2>, &transpose, &adam<Avx2>}; }

}  // namespace otec::gemm

#else

namespace otec::gemm {
Kernels avx2_kernels() { return {"avx2", nullptr, nullptr, nullptr}; }
}  // namespace otec::gemm

#endif
