// The GEMM kernels for AVX-512F: 16 lanes, 32 registers. Compiled with -mavx512f whatever
// the build's level, and called only where the CPU has it (core/nn/gemm.cpp).
#include "core/nn/gemm_kernels.hpp"

#if defined(__x86_64__)
#include <immintrin.h>

#include "core/nn/gemm_tiles.hpp"

// GCC 12 reports its own AVX-512 intrinsics (_mm512_set1_ps, ...) as reading an uninitialized
// value once they are inlined here (GCC bug 105593); the report is about the header, not us.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

namespace otec::gemm {
namespace {

struct Avx512 {
  using V = __m512;
  static constexpr Index kLanes = 16;
  // 4 × 6 = 24 accumulators, 4 column loads and a broadcast; 16 chains for a vector.
  static constexpr int kPackets = 4, kColumns = 6, kTallPackets = 16;
  static __mmask16 first(Index n) { return static_cast<__mmask16>((1U << n) - 1U); }
  static V zero() { return _mm512_setzero_ps(); }
  static V load(const float* p) { return _mm512_loadu_ps(p); }
  static V load_first(const float* p, Index n) { return _mm512_maskz_loadu_ps(first(n), p); }
  static void store(float* p, V v) { _mm512_storeu_ps(p, v); }
  static void store_first(float* p, V v, Index n) { _mm512_mask_storeu_ps(p, first(n), v); }
  static V broadcast(float x) { return _mm512_set1_ps(x); }
  static V fma(V a, V b, V c) { return _mm512_fmadd_ps(a, b, c); }
  static V add(V a, V b) { return _mm512_add_ps(a, b); }
  static V sub(V a, V b) { return _mm512_sub_ps(a, b); }
  static V mul(V a, V b) { return _mm512_mul_ps(a, b); }
  static V div(V a, V b) { return _mm512_div_ps(a, b); }
  static V sqrt(V a) { return _mm512_sqrt_ps(a); }
  static V relu(V v) { return _mm512_max_ps(_mm512_setzero_ps(), v); }
  static V gated(V v, V g) { return _mm512_maskz_mov_ps(_mm512_cmp_ps_mask(g, _mm512_setzero_ps(), _CMP_GT_OQ), v); }
};

// Columns [j, j + 16) of rows [i, i + 16) of s become rows of d, gated as d.
void transpose16(const float* s, Index lds, float* d, Index ldd, const float* gate) {
  __m512 r[16], t[16];
  for (int i = 0; i < 16; ++i) r[i] = _mm512_loadu_ps(s + i * lds);
  for (int i = 0; i < 16; i += 2) {
    t[i] = _mm512_unpacklo_ps(r[i], r[i + 1]);
    t[i + 1] = _mm512_unpackhi_ps(r[i], r[i + 1]);
  }
  for (int i = 0; i < 16; i += 4) {
    r[i] = _mm512_shuffle_ps(t[i], t[i + 2], 0x44);
    r[i + 1] = _mm512_shuffle_ps(t[i], t[i + 2], 0xEE);
    r[i + 2] = _mm512_shuffle_ps(t[i + 1], t[i + 3], 0x44);
    r[i + 3] = _mm512_shuffle_ps(t[i + 1], t[i + 3], 0xEE);
  }
  for (int i = 0; i < 4; ++i) {
    t[i] = _mm512_shuffle_f32x4(r[i], r[4 + i], 0x88);
    t[4 + i] = _mm512_shuffle_f32x4(r[i], r[4 + i], 0xDD);
    t[8 + i] = _mm512_shuffle_f32x4(r[8 + i], r[12 + i], 0x88);
    t[12 + i] = _mm512_shuffle_f32x4(r[8 + i], r[12 + i], 0xDD);
  }
  for (int i = 0; i < 4; ++i) {
    r[i] = _mm512_shuffle_f32x4(t[i], t[8 + i], 0x88);
    r[8 + i] = _mm512_shuffle_f32x4(t[i], t[8 + i], 0xDD);
    r[4 + i] = _mm512_shuffle_f32x4(t[4 + i], t[12 + i], 0x88);
    r[12 + i] = _mm512_shuffle_f32x4(t[4 + i], t[12 + i], 0xDD);
  }
  for (int i = 0; i < 16; ++i) {
    if (gate != nullptr) r[i] = Avx512::gated(r[i], _mm512_loadu_ps(gate + i * ldd));
    _mm512_storeu_ps(d + i * ldd, r[i]);
  }
}

void transpose(const Transpose& t) {
  const Index rows16 = t.rows / 16 * 16, cols16 = t.cols / 16 * 16;
  for (Index j = 0; j < cols16; j += 16)
    for (Index i = 0; i < rows16; i += 16)
      transpose16(t.s + i + j * t.lds, t.lds, t.d + j + i * t.ldd, t.ldd,
                  t.gate == nullptr ? nullptr : t.gate + j + i * t.ldd);
  transpose_elements(t, rows16, cols16);
}

}  // namespace

Kernels avx512_kernels() { return {"avx512", &multiply<Avx512>, &transpose, &adam<Avx512>}; }

}  // namespace otec::gemm

#else

namespace otec::gemm {
Kernels avx512_kernels() { return {"avx512", nullptr, nullptr, nullptr}; }
}  // namespace otec::gemm

#endif
