#include "core/nn/gemm.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#if defined(EIGEN_VECTORIZE_AVX512)
#include <immintrin.h>
#define OTEC_GEMM_KERNELS 1
// GCC 12 reports its own AVX-512 intrinsics (_mm512_set1_ps, ...) as reading an uninitialized
// value once they are inlined here (GCC bug 105593); the report is about the header, not us.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
#else
#define OTEC_GEMM_KERNELS 0
#endif

namespace otec {

namespace {

// The Eigen expressions the kernels reproduce, and what every other shape runs.
void product_by_eigen(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF c, const RowEpilogue& epilogue) {
  c.noalias() = a * b;
  if (epilogue.bias != nullptr) c.colwise() += Eigen::Map<const Eigen::VectorXf>(epilogue.bias, c.rows());
  if (epilogue.relu) c = c.cwiseMax(0.0F);
}

void product_transposed_lhs_by_eigen(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF c,
                                     const ReluGate& gate) {
  c.noalias() = a.transpose() * b;
  if (gate.active != nullptr) {
    const Eigen::Map<const Eigen::MatrixXf, 0, Eigen::OuterStride<>> active(gate.active, c.rows(), c.cols(),
                                                                            Eigen::OuterStride<>(gate.stride));
    c = (active.array() > 0.0F).select(c, 0.0F);
  }
}

// c = (accumulate ? c : 0) + a·bᵀ.
void transposed_rhs_by_eigen(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF& c, bool accumulate) {
  if (!accumulate) c.setZero();
  c.noalias() += a * b.transpose();
}

}  // namespace

#if OTEC_GEMM_KERNELS
namespace {

using Index = Eigen::Index;

// Eigen's float GEMM kernel with AVX-512: row panels of 3 packets of 16 (mr = 48), 4 columns.
using EigenTraits = Eigen::internal::gebp_traits<float, float>;
static_assert(EigenTraits::LhsProgress == 16 && EigenTraits::mr == 48 && EigenTraits::nr == 4,
              "the kernels follow Eigen 3.4's AVX-512 float GEMM; update them with Eigen");
constexpr Index kPacket = 16;

// How Eigen blocks an m×n×k product (rows m of the result): depth blocks of kc, row chunks of mc.
struct EigenBlocking {
  Index depth_block = 0;
  Index row_chunk = 0;
};

// Eigen's blocking when it runs the product through its blocked GEMM with every row chunk a
// whole number of packets and whole 4-column panels — the cases the kernels reproduce;
// nothing otherwise (Eigen then takes other paths: coefficient-wise products below
// EIGEN_GEMM_TO_COEFFBASED_THRESHOLD, GEMV for a vector result, or remainder kernels).
std::optional<EigenBlocking> eigen_blocking(Index m, Index n, Index k) {
  if (m <= 1 || n <= 1 || k == 0 || m + n + k < 20 || n % 4 != 0) return std::nullopt;
  Index kc = k, mc = m, nc = n;
  Eigen::internal::computeProductBlockingSizes<float, float, 1, Index>(kc, mc, nc, 1);
  mc = std::min(m, mc);
  if (mc % kPacket != 0 || (m % mc) % kPacket != 0) return std::nullopt;
  return EigenBlocking{kc, mc};
}

// Within a row chunk of `rows`, Eigen's kernel sums rows [0, sequential_rows) as one chain per
// element (panels of 3 and 2 packets) and the rest (one packet) with two accumulators.
Index sequential_rows(Index rows) {
  const Index three = rows / (3 * kPacket) * (3 * kPacket);
  return three + (rows - three) / (2 * kPacket) * (2 * kPacket);
}

// c(i,j) (+)= Σ_k A(i,k)·B(k,j) over one depth block, A(i,k) = a[i + k·lda] (packets along i),
// B(k,j) = b[k·b_row + j·b_col] (broadcast), c column-major.
struct Operands {
  const float* a;
  Index lda;
  const float* b;
  Index b_row, b_col;
  float* c;
  Index ldc;
};

// What a tile does with a block's sum: c = (accumulate ? c : 0) + sum, then — after the last
// depth block of a product with an epilogue — + bias (per row) and max(0, ·), the floats the
// separate passes c.colwise() += bias and c = c.cwiseMax(0) compute (Eigen's pmax(a, 0) is
// _mm512_max_ps(0, a)).
struct Store {
  bool accumulate = false;
  const float* bias = nullptr;
  bool relu = false;
  ReluGate gate{};  // then zero where the gate is not positive (laid out as c)
};

inline __m512 finish(const Store& s, __m512 before, __m512 sum, Index row, Index col) {
  __m512 value = _mm512_add_ps(before, sum);
  if (s.bias != nullptr) value = _mm512_add_ps(value, _mm512_loadu_ps(s.bias + row));
  if (s.relu) value = _mm512_max_ps(_mm512_setzero_ps(), value);
  if (s.gate.active != nullptr) {
    const __m512 gate = _mm512_loadu_ps(s.gate.active + row + col * s.gate.stride);
    value = _mm512_maskz_mov_ps(_mm512_cmp_ps_mask(gate, _mm512_setzero_ps(), _CMP_GT_OQ), value);
  }
  return value;
}

// One P-packet × NR tile over depth [k0, k0 + depth). Sequential: acc = fma(a, b, acc) for
// k in order. Paired (Eigen's one-packet panel): even steps of the 8-step peeled part into
// acc, odd steps into a second accumulator, the two added, then the remaining steps into acc.
// Either way the block's sum is then added to c (or to zero, for the first block of c = a·b),
// as Eigen adds alpha·acc with alpha = 1.
template <int P, int NR, bool Paired>
inline void tile(const Operands& o, Index i, Index j, Index k0, Index depth, const Store& store) {
  __m512 acc[P][NR];
  for (int p = 0; p < P; ++p)
    for (int q = 0; q < NR; ++q) acc[p][q] = _mm512_setzero_ps();
  const float* a = o.a + i + k0 * o.lda;
  const float* b = o.b + k0 * o.b_row + j * o.b_col;
  const auto step = [&](Index k, __m512(&into)[P][NR]) {
    __m512 column[P];
    for (int p = 0; p < P; ++p) column[p] = _mm512_loadu_ps(a + k * o.lda + kPacket * p);
    for (int q = 0; q < NR; ++q) {
      const __m512 broadcast = _mm512_set1_ps(b[k * o.b_row + q * o.b_col]);
      for (int p = 0; p < P; ++p) into[p][q] = _mm512_fmadd_ps(column[p], broadcast, into[p][q]);
    }
  };
  Index k = 0;
  if constexpr (Paired) {
    __m512 odd[P][NR];
    for (int p = 0; p < P; ++p)
      for (int q = 0; q < NR; ++q) odd[p][q] = _mm512_setzero_ps();
    for (const Index peeled = depth & ~Index(7); k < peeled; k += 2) {
      step(k, acc);
      step(k + 1, odd);
    }
    for (int p = 0; p < P; ++p)
      for (int q = 0; q < NR; ++q) acc[p][q] = _mm512_add_ps(acc[p][q], odd[p][q]);
  }
  for (; k < depth; ++k) step(k, acc);
  for (int q = 0; q < NR; ++q) {
    float* c = o.c + i + (j + q) * o.ldc;
    for (int p = 0; p < P; ++p) {
      const __m512 before = store.accumulate ? _mm512_loadu_ps(c + kPacket * p) : _mm512_setzero_ps();
      _mm512_storeu_ps(c + kPacket * p, finish(store, before, acc[p][q], i + kPacket * p, j + q));
    }
  }
}

// Rows [i, i + P packets) × columns [col_begin, col_end) (a multiple of 4).
template <int P, bool Paired>
void panel(const Operands& o, Index i, Index col_begin, Index col_end, Index k0, Index depth, const Store& store) {
  Index j = col_begin;
  for (; j + 8 <= col_end; j += 8) tile<P, 8, Paired>(o, i, j, k0, depth, store);
  for (; j < col_end; j += 4) tile<P, 4, Paired>(o, i, j, k0, depth, store);
}

// Rows [row_begin, row_end) (whole packets) × columns [col_begin, col_end), in panels of 3
// packets but 4 packets as 2 + 2: a 1-packet panel has too few accumulators to keep both FMA
// pipes busy.
template <bool Paired>
void tiles(const Operands& o, Index row_begin, Index row_end, Index col_begin, Index col_end, Index k0, Index depth,
           const Store& store) {
  Index i = row_begin;
  for (; i + 3 * kPacket <= row_end && row_end - i != 4 * kPacket; i += 3 * kPacket)
    panel<3, Paired>(o, i, col_begin, col_end, k0, depth, store);
  for (; i + 2 * kPacket <= row_end; i += 2 * kPacket) panel<2, Paired>(o, i, col_begin, col_end, k0, depth, store);
  for (; i < row_end; i += kPacket) panel<1, Paired>(o, i, col_begin, col_end, k0, depth, store);
}

// The transposed product's panels: its rows are a minibatch (64), so 4 packets × 6 columns
// (24 accumulators, 4 loads and 6 broadcasts per 24 FMAs), narrower at the region's end.
// Paired tiles hold two accumulators per element, so 3 columns (24) and 2, not 6 (48 would
// not fit in the 32 registers). Regions are whole packets wide, so the widths add up.
template <bool Paired>
void tall_tiles(const Operands& o, Index row_begin, Index row_end, Index col_begin, Index col_end, Index k0,
                Index depth, const Store& store) {
  Index i = row_begin;
  for (; i + 4 * kPacket <= row_end; i += 4 * kPacket) {
    Index j = col_begin;
    if constexpr (Paired) {
      for (; col_end - j >= 3 && col_end - j != 4; j += 3) tile<4, 3, true>(o, i, j, k0, depth, store);
    } else {
      for (; j + 6 <= col_end; j += 6) tile<4, 6, false>(o, i, j, k0, depth, store);
      for (; j + 4 <= col_end; j += 4) tile<4, 4, false>(o, i, j, k0, depth, store);
    }
    for (; j < col_end; j += 2) tile<4, 2, Paired>(o, i, j, k0, depth, store);
  }
  if (i < row_end) tiles<Paired>(o, i, row_end, col_begin, col_end, k0, depth, store);
}

// Eigen's row chunks of an m-row result and, within each, its depth blocks in order:
// visit(first, paired, end, k0, depth) with rows [first, paired) summed as one chain and
// [paired, end) with two accumulators.
template <typename Visit>
void for_each_eigen_block(Index m, Index k, const EigenBlocking& blocking, const Visit& visit) {
  for (Index i2 = 0; i2 < m; i2 += blocking.row_chunk) {
    const Index end = std::min(i2 + blocking.row_chunk, m);
    const Index paired = i2 + sequential_rows(end - i2);
    for (Index k2 = 0; k2 < k; k2 += blocking.depth_block)
      visit(i2, paired, end, k2, std::min(blocking.depth_block, k - k2));
  }
}

// o.c (m×n) (+)= A·B with Eigen's order for a product whose result rows are these rows.
// The epilogue and the gate apply once, after the last depth block.
void multiply(const Operands& o, Index m, Index n, Index k, const EigenBlocking& blocking, bool accumulate,
              const RowEpilogue& epilogue = {}, const ReluGate& gate = {}) {
  for_each_eigen_block(m, k, blocking, [&](Index first, Index paired, Index end, Index k0, Index depth) {
    Store store{accumulate || k0 > 0};
    if (k0 + depth == k) store = {store.accumulate, epilogue.bias, epilogue.relu, gate};
    tiles<false>(o, first, paired, 0, n, k0, depth, store);
    tiles<true>(o, paired, end, 0, n, k0, depth, store);
  });
}

// Eigen's kernel takes the rows of a result short of a quarter packet (fewer than 4: the
// output layers' 3 rows) one at a time, each with a 4-column panel as one packet whose lane
// 4r + q sums over the depth k ≡ r (mod 4), in four accumulators for k mod 16 in 0–3, 4–7,
// 8–11 and 12–15. Numbered by l = k mod 16, that is 16 chains of fused multiply-adds per
// element, chain(l) over k = l, l + 16, ... of the whole 16-steps; then Eigen adds
// t_r = (chain(r) + chain(4 + r)) + (chain(8 + r) + chain(12 + r)), continues t_r over
// the remaining whole 4-steps, reduces (t_0 + t_2) + (t_1 + t_3), continues that over the last
// single steps, and adds the block's sum to c.
constexpr Index kFewRows = 4;
constexpr Index kMaxFewRowsDepth = 1024;  // the transposed rows of one depth block, on the stack

std::optional<EigenBlocking> few_rows_blocking(Index m, Index n, Index k) {
  if (m <= 1 || m >= kFewRows || n <= 1 || k == 0 || m + n + k < 20 || n % 4 != 0) return std::nullopt;
  Index kc = k, mc = m, nc = n;
  Eigen::internal::computeProductBlockingSizes<float, float, 1, Index>(kc, mc, nc, 1);
  if (kc > kMaxFewRowsDepth) return std::nullopt;
  return EigenBlocking{kc, m};
}

// What c becomes from its value before the block and the block's sum, as Store for a packet.
inline float finish_scalar(const Store& s, float before, float sum, Index row) {
  float value = before + sum;
  if (s.bias != nullptr) value += s.bias[row];
  if (s.relu) value = 0.0F > value ? 0.0F : value;  // _mm512_max_ps(0, value), lane by lane
  return value;
}

// The sum of one element from its 16 chains, lanes l of `chains`: t_r, the 4-steps
// [quads_begin, quads_end) with A(i, k) = a_row[k] and B(k) = b_col[k], the reduction, and
// the single steps up to `depth`.
inline float few_rows_sum(__m512 chains, const float* a_row, const float* b_col, Index quads_begin, Index quads_end,
                          Index depth) {
  // Lane l holds chain(l): add 128-bit lanes pairwise within each 256-bit half (lane r gets
  // chain(r) + chain(4 + r), lane 8 + r chain(8 + r) + chain(12 + r)), then the halves.
  const __m512 pairs = _mm512_add_ps(chains, _mm512_shuffle_f32x4(chains, chains, 0xB1));
  const __m512 fours = _mm512_add_ps(pairs, _mm512_shuffle_f32x4(pairs, pairs, 0x4E));
  alignas(64) float t[16];
  _mm512_store_ps(t, fours);
  for (Index k = quads_begin; k < quads_end; k += 4)
    for (Index r = 0; r < 4; ++r) t[r] = std::fma(b_col[k + r], a_row[k + r], t[r]);
  float sum = (t[0] + t[2]) + (t[1] + t[3]);
  for (Index k = quads_end; k < depth; ++k) sum = std::fma(b_col[k], a_row[k], sum);
  return sum;
}

// c (m × n, m < 4) = A·B, then the epilogue, for B(k, j) = b[k + j·ldb] (columns contiguous
// along the depth, as in the forward product): an element's 16 chains are one packet along
// k, with A's rows transposed per depth block so that they are contiguous too.
void few_rows_along_depth(const float* a, Index lda, const float* b, Index ldb, float* c, Index ldc, Index m, Index n,
                          Index k, const EigenBlocking& blocking, const RowEpilogue& epilogue) {
  alignas(64) float rows[(kFewRows - 1) * kMaxFewRowsDepth];
  for (Index k0 = 0; k0 < k; k0 += blocking.depth_block) {
    const Index depth = std::min(blocking.depth_block, k - k0);
    const Index sixteens = depth / 16 * 16, quads = depth / 4 * 4;
    for (Index i = 0; i < m; ++i)
      for (Index kk = 0; kk < depth; ++kk) rows[i * depth + kk] = a[i + (k0 + kk) * lda];
    Store store{k0 > 0};
    if (k0 + depth == k) store = {store.accumulate, epilogue.bias, epilogue.relu};
    // Four columns at once: up to 12 independent chains hide the multiply-adds' latency.
    for (Index j = 0; j < n; j += 4) {
      __m512 chains[kFewRows - 1][4];
      for (Index i = 0; i < m; ++i)
        for (auto& x : chains[i]) x = _mm512_setzero_ps();
      for (Index kk = 0; kk < sixteens; kk += 16) {
        for (Index q = 0; q < 4; ++q) {
          const __m512 column = _mm512_loadu_ps(b + k0 + kk + (j + q) * ldb);
          for (Index i = 0; i < m; ++i)
            chains[i][q] = _mm512_fmadd_ps(column, _mm512_loadu_ps(rows + i * depth + kk), chains[i][q]);
        }
      }
      for (Index q = 0; q < 4; ++q) {
        for (Index i = 0; i < m; ++i) {
          const float sum =
              few_rows_sum(chains[i][q], rows + i * depth, b + k0 + (j + q) * ldb, sixteens, quads, depth);
          float& out = c[i + (j + q) * ldc];
          out = finish_scalar(store, store.accumulate ? out : 0.0F, sum, i);
        }
      }
    }
  }
}

// c (m × n, m < 4) (+)= A·B for B(k, j) = b[j + k·ldb] (rows contiguous along the columns,
// as in the weight gradient's bᵀ): the same chains with packets along 16 columns, one
// accumulator per chain, A broadcast.
void few_rows_along_columns(const float* a, Index lda, const float* b, Index ldb, float* c, Index ldc, Index m, Index n,
                            Index k, const EigenBlocking& blocking, bool accumulate) {
  for (Index k0 = 0; k0 < k; k0 += blocking.depth_block) {
    const Index depth = std::min(blocking.depth_block, k - k0);
    const Index sixteens = depth / 16 * 16, quads = depth / 4 * 4;
    const bool add_to_c = accumulate || k0 > 0;
    for (Index i = 0; i < m; ++i) {
      const float* row = a + i + k0 * lda;  // A(i, k0 + kk) = row[kk·lda]
      for (Index j = 0; j < n; j += kPacket) {
        const __mmask16 lanes = n - j >= kPacket ? __mmask16(0xFFFF) : __mmask16((1U << (n - j)) - 1);
        const float* column = b + j + k0 * ldb;  // B(k0 + kk, j..) = column[kk·ldb ..]
        __m512 chain[16];
        for (auto& x : chain) x = _mm512_setzero_ps();
        for (Index kk = 0; kk < sixteens; kk += 16)
          for (Index l = 0; l < 16; ++l)
            chain[l] = _mm512_fmadd_ps(_mm512_maskz_loadu_ps(lanes, column + (kk + l) * ldb),
                                       _mm512_set1_ps(row[(kk + l) * lda]), chain[l]);
        __m512 t[4];
        for (int r = 0; r < 4; ++r)
          t[r] = _mm512_add_ps(_mm512_add_ps(chain[r], chain[4 + r]), _mm512_add_ps(chain[8 + r], chain[12 + r]));
        for (Index kk = sixteens; kk < quads; kk += 4)
          for (int r = 0; r < 4; ++r)
            t[r] = _mm512_fmadd_ps(_mm512_maskz_loadu_ps(lanes, column + (kk + r) * ldb),
                                   _mm512_set1_ps(row[(kk + r) * lda]), t[r]);
        __m512 sum = _mm512_add_ps(_mm512_add_ps(t[0], t[2]), _mm512_add_ps(t[1], t[3]));
        for (Index kk = quads; kk < depth; ++kk)
          sum = _mm512_fmadd_ps(_mm512_maskz_loadu_ps(lanes, column + kk * ldb), _mm512_set1_ps(row[kk * lda]), sum);
        float* out = c + i + j * ldc;
        alignas(64) float lane[16];
        _mm512_store_ps(lane, sum);
        for (Index q = 0; q < std::min(kPacket, n - j); ++q) out[q * ldc] = (add_to_c ? out[q * ldc] : 0.0F) + lane[q];
      }
    }
  }
}

// c (+)= a·bᵀ: A is a (packets along its rows), B(k, j) = b(j, k).
void transposed_rhs(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF& c, bool accumulate) {
  if (const auto few = few_rows_blocking(a.rows(), b.rows(), a.cols())) {
    few_rows_along_columns(a.data(), a.outerStride(), b.data(), b.outerStride(), c.data(), c.outerStride(), a.rows(),
                           b.rows(), a.cols(), *few, accumulate);
    return;
  }
  const auto blocking = eigen_blocking(a.rows(), b.rows(), a.cols());
  if (!blocking) {
    transposed_rhs_by_eigen(a, b, c, accumulate);
    return;
  }
  const Operands o{a.data(), a.outerStride(), b.data(), b.outerStride(), 1, c.data(), c.outerStride()};
  multiply(o, a.rows(), b.rows(), a.cols(), *blocking, accumulate);
}

// c = a·b for a single column b (m × k times k × 1), in the order of Eigen 3.4's column-major
// GEMV: columns in chunks (16 when k ≥ 128, all k otherwise), one fused multiply-add chain
// per chunk and element, the chunk sums added to c (zero first) in turn. Eigen walks each
// chunk in row panels of 8 packets; here each column of a panel of up to 16 packets is one
// contiguous read, so the matrix streams through in memory order.
template <int P>
inline void gemv_panel(const float* a, Index lda, Index k, const float* b, Index chunk, float* c, Index row,
                       const RowEpilogue& epilogue) {
  for (Index j2 = 0; j2 < k; j2 += chunk) {
    __m512 acc[P];
    for (int p = 0; p < P; ++p) acc[p] = _mm512_setzero_ps();
    for (Index j = j2, end = std::min(j2 + chunk, k); j < end; ++j) {
      const __m512 broadcast = _mm512_set1_ps(b[j]);
      for (int p = 0; p < P; ++p)
        acc[p] = _mm512_fmadd_ps(_mm512_loadu_ps(a + j * lda + kPacket * p), broadcast, acc[p]);
    }
    Store store{j2 > 0};
    if (j2 + chunk >= k) store = {store.accumulate, epilogue.bias, epilogue.relu};
    for (int p = 0; p < P; ++p) {
      const __m512 before = store.accumulate ? _mm512_loadu_ps(c + kPacket * p) : _mm512_setzero_ps();
      _mm512_storeu_ps(c + kPacket * p, finish(store, before, acc[p], row + kPacket * p, 0));
    }
  }
}

void gemv(const float* a, Index lda, Index m, Index k, const float* b, float* c, const RowEpilogue& epilogue) {
  const Index chunk = k < 128 ? k : (lda * static_cast<Index>(sizeof(float)) < 32000 ? 16 : 4);
  Index i = 0;
  for (; i + 16 * kPacket <= m; i += 16 * kPacket) gemv_panel<16>(a + i, lda, k, b, chunk, c + i, i, epilogue);
  for (; i + 4 * kPacket <= m; i += 4 * kPacket) gemv_panel<4>(a + i, lda, k, b, chunk, c + i, i, epilogue);
  for (; i < m; i += kPacket) gemv_panel<1>(a + i, lda, k, b, chunk, c + i, i, epilogue);
}

// Columns j of block 16×16 (s, column stride lds) become rows of d (column stride ldd); with
// a gate (laid out as d), entries whose gate is not positive become +0, as Eigen's
// (gate > 0).select(d, 0) makes them.
inline void transpose16(const float* s, Index lds, float* d, Index ldd, const float* gate) {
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
    if (gate != nullptr) {
      const __mmask16 open = _mm512_cmp_ps_mask(_mm512_loadu_ps(gate + i * ldd), _mm512_setzero_ps(), _CMP_GT_OQ);
      r[i] = _mm512_maskz_mov_ps(open, r[i]);
    }
    _mm512_storeu_ps(d + i * ldd, r[i]);
  }
}

// d (cols × rows, column stride ldd) = sᵀ for s (rows × cols, column stride lds), gated when
// `gate` (laid out as d) is given.
void transpose(const float* s, Index rows, Index cols, Index lds, float* d, Index ldd, const float* gate = nullptr) {
  const Index rows16 = rows / 16 * 16, cols16 = cols / 16 * 16;
  for (Index j = 0; j < cols16; j += 16)
    for (Index i = 0; i < rows16; i += 16)
      transpose16(s + i + j * lds, lds, d + j + i * ldd, ldd, gate == nullptr ? nullptr : gate + j + i * ldd);
  for (Index j = 0; j < cols; ++j) {
    for (Index i = j < cols16 ? rows16 : 0; i < rows; ++i) {
      const float value = s[i + j * lds];
      d[j + i * ldd] = gate == nullptr || gate[j + i * ldd] > 0.0F ? value : 0.0F;
    }
  }
}

}  // namespace

bool gemm_kernels_available() { return true; }

void product(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF c, const RowEpilogue& epilogue) {
  const Index m = a.rows(), k = a.cols();
  // Eigen multiplies by one column with its GEMV once the sizes pass its coefficient-wise
  // threshold; the rows must be whole packets (Eigen's remainder rows take another path).
  if (b.cols() == 1 && m > 1 && k > 0 && m + k + 1 >= 20 && m % kPacket == 0) {
    gemv(a.data(), a.outerStride(), m, k, b.data(), c.data(), epilogue);
    return;
  }
  if (const auto few = few_rows_blocking(m, b.cols(), k)) {
    few_rows_along_depth(a.data(), a.outerStride(), b.data(), b.outerStride(), c.data(), c.outerStride(), m, b.cols(),
                         k, *few, epilogue);
    return;
  }
  const auto blocking = eigen_blocking(a.rows(), b.cols(), a.cols());
  if (!blocking) {
    product_by_eigen(a, b, c, epilogue);
    return;
  }
  const Operands o{a.data(), a.outerStride(), b.data(), 1, b.outerStride(), c.data(), c.outerStride()};
  multiply(o, a.rows(), b.cols(), a.cols(), *blocking, false, epilogue);
}

void product_add_transposed_rhs(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF c) {
  transposed_rhs(a, b, c, true);
}

void product_transposed_rhs(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF c) {
  transposed_rhs(a, b, c, false);
}

void product_transposed_lhs(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF c, GemmScratch& scratch,
                            const ReluGate& gate) {
  const Index m = a.cols(), n = b.cols(), k = a.rows();
  const auto blocking = eigen_blocking(m, n, k);
  const auto room = static_cast<std::size_t>(n * std::max(k, m));
  if (!blocking || n % kPacket != 0 || scratch.rhs_transposed.size() < room ||
      scratch.product_transposed.size() < room || (gate.active != nullptr && gate.stride != c.outerStride())) {
    product_transposed_lhs_by_eigen(a, b, c, gate);
    return;
  }
  if (m * k <= n * (k + m) && scratch.rhs_transposed.size() >= static_cast<std::size_t>(m * k)) {
    // A short depth (the output layers' 3 and 1 rows): transposing a (m·k floats) costs
    // less than transposing b and c, and c is then computed where it lies, as a·b is.
    float* at = scratch.rhs_transposed.data();
    transpose(a.data(), k, m, a.outerStride(), at, m);
    const Operands o{at, m, b.data(), 1, b.outerStride(), c.data(), c.outerStride()};
    multiply(o, m, n, k, *blocking, false, {}, gate);
    return;
  }
  // cᵀ (n × m) = bᵀ·a: packets run along the n columns of b, a(k, i) is broadcast, and
  // Eigen's row panels of c become column panels of cᵀ.
  float* bt = scratch.rhs_transposed.data();
  float* ct = scratch.product_transposed.data();
  transpose(b.data(), k, n, b.outerStride(), bt, n);
  const Operands o{bt, n, a.data(), 1, a.outerStride(), ct, n};
  for_each_eigen_block(m, k, *blocking, [&](Index first, Index paired, Index end, Index k0, Index depth) {
    tall_tiles<false>(o, 0, n, first, paired, k0, depth, Store{k0 > 0});
    tall_tiles<true>(o, 0, n, paired, end, k0, depth, Store{k0 > 0});
  });
  transpose(ct, n, m, n, c.data(), c.outerStride(), gate.active);
}

#else  // no AVX-512: Eigen's own products

bool gemm_kernels_available() { return false; }

void product(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF c, const RowEpilogue& epilogue) {
  product_by_eigen(a, b, c, epilogue);
}

void product_add_transposed_rhs(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF c) {
  transposed_rhs_by_eigen(a, b, c, true);
}

void product_transposed_rhs(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF c) {
  transposed_rhs_by_eigen(a, b, c, false);
}

void product_transposed_lhs(const ConstMatrixRefF& a, const ConstMatrixRefF& b, MatrixRefF c, GemmScratch&,
                            const ReluGate& gate) {
  product_transposed_lhs_by_eigen(a, b, c, gate);
}

#endif

}  // namespace otec
