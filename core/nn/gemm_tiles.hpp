#pragma once
// The kernels' loops, written once over a SIMD type S and compiled once per instruction set
// (gemm_avx512.cpp, gemm_avx2.cpp, gemm_scalar.cpp). Include it only there: everything here
// has internal linkage, so each set keeps its own copy (gemm_kernels.hpp says why).
//
// S provides V (the vector), kLanes, kPackets × kColumns (the accumulator tile of a product
// with several columns: as many chains as the registers hold with room for the operands),
// kTallPackets (the tile of a matrix–vector product), and zero, load, load_first(p, n) (the
// first n lanes, the rest 0), store, store_first, broadcast, fma(a, b, c) = a·b + c in one
// rounding, add, sub, mul, div, sqrt (exact), relu (max(0, v) as _mm_max_ps(0, v)) and gated
// (v where g > 0, else +0).
#include "core/nn/gemm_kernels.hpp"

namespace otec::gemm {
namespace {

// The epilogue of one packet: sum → C, rows [i, i + count) of column j, in the canonical order.
template <class S>
inline void finish(const Multiply& m, typename S::V sum, Index i, Index j, Index count) {
  using V = typename S::V;
  const bool whole = count == S::kLanes;
  if (m.c_row == 1 && (m.gate == nullptr || m.gate_row == 1)) {
    float* c = m.c + i + j * m.c_col;
    V value = sum;
    if (m.accumulate) value = S::add(whole ? S::load(c) : S::load_first(c, count), value);
    if (m.row_bias != nullptr)
      value = S::add(value, whole ? S::load(m.row_bias + i) : S::load_first(m.row_bias + i, count));
    if (m.col_bias != nullptr) value = S::add(value, S::broadcast(m.col_bias[j]));
    if (m.relu) value = S::relu(value);
    if (m.gate != nullptr) {
      const float* g = m.gate + i + j * m.gate_col;
      value = S::gated(value, whole ? S::load(g) : S::load_first(g, count));
    }
    if (whole) {
      S::store(c, value);
    } else {
      S::store_first(c, value, count);
    }
    return;
  }
  // C strided along i (a transposed result): the same operations, element by element.
  alignas(64) float lane[S::kLanes];
  S::store(lane, sum);
  for (Index r = 0; r < count; ++r) {
    float* c = m.c + (i + r) * m.c_row + j * m.c_col;
    float value = lane[r];
    if (m.accumulate) value = *c + value;
    if (m.row_bias != nullptr) value = value + m.row_bias[i + r];
    if (m.col_bias != nullptr) value = value + m.col_bias[j];
    if (m.relu) value = 0.0F > value ? 0.0F : value;
    if (m.gate != nullptr && !(m.gate[(i + r) * m.gate_row + j * m.gate_col] > 0.0F)) value = 0.0F;
    *c = value;
  }
}

// Rows [i, i + P packets) × columns [j, j + NR), the last packet `last` lanes deep when
// Partial: P·NR independent chains, each one element's sum over the whole depth.
template <class S, int P, int NR, bool Partial>
void tile(const Multiply& m, Index i, Index j, Index last) {
  using V = typename S::V;
  constexpr Index kLanes = S::kLanes;
  V acc[P][NR];
  for (int p = 0; p < P; ++p)
    for (int q = 0; q < NR; ++q) acc[p][q] = S::zero();
  const float* a = m.a + i * m.a_row;
  const Index packet = kLanes * m.a_row;
  const float* b = m.b + j * m.b_col;
  for (Index l = 0; l < m.depth; ++l, a += m.a_depth, b += m.b_depth) {
    V column[P];
    for (int p = 0; p < P; ++p)
      column[p] = Partial && p == P - 1 ? S::load_first(a + packet * p, last) : S::load(a + packet * p);
    for (int q = 0; q < NR; ++q) {
      const V x = S::broadcast(b[q * m.b_col]);
      for (int p = 0; p < P; ++p) acc[p][q] = S::fma(column[p], x, acc[p][q]);
    }
  }
  for (int q = 0; q < NR; ++q)
    for (int p = 0; p < P; ++p) finish<S>(m, acc[p][q], i + kLanes * p, j + q, Partial && p == P - 1 ? last : kLanes);
}

template <class S, int P, int NR>
void run_tile(const Multiply& m, Index i, Index j, Index last) {
  if (last == S::kLanes) {
    tile<S, P, NR, false>(m, i, j, last);
  } else {
    tile<S, P, NR, true>(m, i, j, last);
  }
}

// The last `left` (< Q + 1) columns of a row panel.
template <class S, int P, int Q>
void column_tail(const Multiply& m, Index i, Index j, Index last, Index left) {
  if constexpr (Q > 0) {
    if (left == Q) {
      run_tile<S, P, Q>(m, i, j, last);
    } else {
      column_tail<S, P, Q - 1>(m, i, j, last, left);
    }
  }
}

template <class S, int P, int NR>
void row_panel(const Multiply& m, Index i, Index last) {
  Index j = 0;
  for (; j + NR <= m.cols; j += NR) run_tile<S, P, NR>(m, i, j, last);
  if (j < m.cols) column_tail<S, P, NR - 1>(m, i, j, last, m.cols - j);
}

// The last rows, `packets` (< P + 1) packets deep.
template <class S, int P, int NR>
void row_tail(const Multiply& m, Index i, Index packets, Index last) {
  if constexpr (P > 0) {
    if (packets == P) {
      row_panel<S, P, NR>(m, i, last);
    } else {
      row_tail<S, P - 1, NR>(m, i, packets, last);
    }
  }
}

template <class S, int P, int NR>
void panels(const Multiply& m) {
  constexpr Index kLanes = S::kLanes, kHeight = P * S::kLanes;
  Index i = 0;
  for (; i + kHeight <= m.rows; i += kHeight) row_panel<S, P, NR>(m, i, kLanes);
  const Index left = m.rows - i;
  if (left > 0) row_tail<S, P, NR>(m, i, (left + kLanes - 1) / kLanes, left % kLanes == 0 ? kLanes : left % kLanes);
}

template <class S>
void multiply(const Multiply& m) {
  if (m.rows <= 0 || m.cols <= 0) return;
  if (m.cols == 1) {
    panels<S, S::kTallPackets, 1>(m);
  } else {
    panels<S, S::kPackets, S::kColumns>(m);
  }
}

// Element by element, all but the block [0, rows_done) × [0, cols_done) that a set's vector
// transposes moved.
inline void transpose_elements(const Transpose& t, Index rows_done, Index cols_done) {
  for (Index j = 0; j < t.cols; ++j) {
    for (Index i = j < cols_done ? rows_done : 0; i < t.rows; ++i) {
      const float value = t.s[i + j * t.lds];
      const Index to = j + i * t.ldd;
      t.d[to] = t.gate == nullptr || t.gate[to] > 0.0F ? value : 0.0F;
    }
  }
}

// Whole packets, then the last floats as one partial packet: the same operations on every float.
template <class S>
void adam(const AdamStep& a) {
  using V = typename S::V;
  const V b1 = S::broadcast(a.b1), keep1 = S::broadcast(a.keep1), b2 = S::broadcast(a.b2);
  const V keep2 = S::broadcast(a.keep2), step_size = S::broadcast(a.step_size);
  const V root_bias2 = S::broadcast(a.root_bias2), eps = S::broadcast(a.eps), scale = S::broadcast(a.scale);
  for (Index i = 0; i < a.size; i += S::kLanes) {
    const Index count = a.size - i < S::kLanes ? a.size - i : S::kLanes;
    const bool whole = count == S::kLanes;
    const auto load = [&](const float* p) { return whole ? S::load(p + i) : S::load_first(p + i, count); };
    const auto store = [&](float* p, V x) {
      if (whole) {
        S::store(p + i, x);
      } else {
        S::store_first(p + i, x, count);
      }
    };
    V g = load(a.g);
    if (a.scaled) g = S::mul(g, scale);  // rounded to float first, as clipping in place was
    const V m = S::fma(g, keep1, S::mul(b1, load(a.m)));
    const V v = S::fma(S::mul(g, g), keep2, S::mul(b2, load(a.v)));
    store(a.m, m);
    store(a.v, v);
    const V change = S::div(S::mul(step_size, m), S::add(S::div(S::sqrt(v), root_bias2), eps));
    store(a.params, S::sub(load(a.params), change));
  }
}

}  // namespace
}  // namespace otec::gemm
