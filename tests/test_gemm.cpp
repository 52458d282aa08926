// core/nn/gemm's kernel sets against the canonical order written out as a plain loop — each
// element one fused multiply–add chain over the depth in order, then c + Σ, + bias, max(0, ·)
// and the gate — bit for bit, on every set this CPU can run: the shapes of the paper's
// networks (256-wide layers, minibatches of 64, evaluation splits, the 3- and 1-row heads,
// single columns), row and column remainders of every size, strided blocks. Since every set
// must equal the loop, AVX2 and AVX-512 equal each other, and a machine of either kind gives
// the same floats.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <vector>

#include "core/common/rng.hpp"
#include "core/nn/gemm.hpp"

using namespace otec;
using Eigen::Index;
using Eigen::MatrixXf;

namespace {

// Normal draws with exact zeros of both signs mixed in, so signed-zero handling is compared too.
MatrixXf random_matrix(Index rows, Index cols, Rng& rng) {
  MatrixXf m(rows, cols);
  for (Index i = 0; i < m.size(); ++i) {
    const double u = rng.uniform();
    m.data()[i] = u < 0.03 ? 0.0F : u < 0.06 ? -0.0F : static_cast<float>(rng.normal());
  }
  return m;
}

bool same_bits(const MatrixXf& a, const MatrixXf& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(float) * static_cast<std::size_t>(a.size())) == 0;
}

// The canonical order: element (i, j) of op(a)·op(b) as one chain, starting from +0.
template <typename A, typename B>
MatrixXf canonical(const A& a, const B& b) {
  MatrixXf c(a.rows(), b.cols());
  for (Index i = 0; i < c.rows(); ++i) {
    for (Index j = 0; j < c.cols(); ++j) {
      float sum = 0.0F;
      for (Index l = 0; l < a.cols(); ++l) sum = std::fma(a(i, l), b(l, j), sum);
      c(i, j) = sum;
    }
  }
  return c;
}

float relu(float x) { return 0.0F > x ? 0.0F : x; }

struct Shape {
  Index m, n, k;  // result m × n, depth k
};

// The paper's products (forward 256×64×256, first layer ×4, heads ×3 and ×1 rows, their input
// gradients of depth 3 and 1, rollouts' single columns, an evaluation split of 884), every row
// remainder of an 8- and a 16-lane vector and of the tiles, column remainders of the 6-column
// tiles, deep and tiny products.
const Shape kShapes[] = {{256, 64, 256}, {256, 64, 4}, {256, 884, 256}, {3, 64, 256},   {1, 64, 256},   {3, 884, 256},
                         {256, 64, 3},   {256, 64, 1}, {256, 1, 256},   {256, 1, 4},    {3, 1, 256},    {1, 1, 256},
                         {3, 256, 64},   {1, 256, 64}, {256, 256, 64},  {256, 4, 64},   {255, 63, 257}, {17, 5, 33},
                         {7, 9, 11},     {1, 1, 1},    {2, 3, 0},       {64, 16, 2000}, {48, 7, 5},     {80, 1, 127},
                         {8016, 1, 13},  {33, 13, 6},  {15, 2, 9},      {23, 12, 4},    {31, 31, 31},   {96, 32, 80},
                         {129, 65, 3},   {5, 40, 17},  {16, 1, 1000},   {40, 130, 2}};

std::vector<GemmPath> supported_paths() {
  std::vector<GemmPath> paths;
  for (const GemmPath p : {GemmPath::scalar, GemmPath::avx2, GemmPath::avx512}) {
    if (gemm_path_supported(p)) paths.push_back(p);
  }
  return paths;
}

}  // namespace

TEST_CASE("another summation order gives other bits, so the comparisons can fail", "[nn][gemm]") {
  // Two interleaved chains (even and odd depths) added at the end: what a kernel that split
  // the depth across lanes or accumulators would compute.
  Rng rng(10);
  const MatrixXf a = random_matrix(64, 256, rng), b = random_matrix(256, 64, rng);
  MatrixXf two_chains(64, 64);
  for (Index i = 0; i < 64; ++i) {
    for (Index j = 0; j < 64; ++j) {
      float even = 0.0F, odd = 0.0F;
      for (Index l = 0; l < 256; l += 2) {
        even = std::fma(a(i, l), b(l, j), even);
        odd = std::fma(a(i, l + 1), b(l + 1, j), odd);
      }
      two_chains(i, j) = even + odd;
    }
  }
  CHECK_FALSE(same_bits(two_chains, canonical(a, b)));
  MatrixXf got(64, 64);
  product(a, b, got);
  CHECK_FALSE(same_bits(two_chains, got));
}

TEST_CASE("product with a bias and ReLU epilogue is the canonical order on every kernel set", "[nn][gemm]") {
  for (const GemmPath path : supported_paths()) {
    CAPTURE(gemm_path_name(path));
    Rng rng(16);
    for (const Shape& s : kShapes) {
      CAPTURE(s.m, s.n, s.k);
      const MatrixXf a = random_matrix(s.m, s.k, rng), b = random_matrix(s.k, s.n, rng);
      const Eigen::VectorXf bias = random_matrix(s.m, 1, rng);
      GemmScratch scratch(std::max(s.m, s.k), s.n);
      for (const bool relu_on : {false, true}) {
        for (GemmScratch* room : {static_cast<GemmScratch*>(nullptr), &scratch}) {
          MatrixXf expected = canonical(a, b), plain = MatrixXf::Constant(s.m, s.n, 7.0F);  // = overwrites
          product(a, b, plain, {}, room, path);
          CHECK(same_bits(plain, expected));
          for (Index i = 0; i < expected.size(); ++i) {
            const float value = expected.data()[i] + bias(i % s.m);
            expected.data()[i] = relu_on ? relu(value) : value;
          }
          MatrixXf got(s.m, s.n);
          product(a, b, got, {bias.data(), relu_on}, room, path);
          CHECK(same_bits(got, expected));
        }
      }
    }
  }
}

TEST_CASE("product_add_transposed_rhs and product_transposed_rhs are the canonical order on every kernel set",
          "[nn][gemm]") {
  for (const GemmPath path : supported_paths()) {
    CAPTURE(gemm_path_name(path));
    Rng rng(12);
    for (const Shape& s : kShapes) {
      CAPTURE(s.m, s.n, s.k);
      const MatrixXf a = random_matrix(s.m, s.k, rng), b = random_matrix(s.n, s.k, rng);
      const MatrixXf before = random_matrix(s.m, s.n, rng);
      const MatrixXf sum = canonical(a, b.transpose());
      MatrixXf added = before;  // c + Σ, element by element
      product_add_transposed_rhs(a, b, added, path);
      CHECK(same_bits(added, MatrixXf(before + sum)));
      MatrixXf written = before;  // `before` is never read
      product_transposed_rhs(a, b, written, path);
      CHECK(same_bits(written, sum));
    }
  }
}

TEST_CASE("product_transposed_lhs, gated or not and with any scratch, is the canonical order on every kernel set",
          "[nn][gemm]") {
  for (const GemmPath path : supported_paths()) {
    CAPTURE(gemm_path_name(path));
    Rng rng(13);
    for (const Shape& s : kShapes) {
      CAPTURE(s.m, s.n, s.k);
      const MatrixXf a = random_matrix(s.k, s.m, rng), b = random_matrix(s.k, s.n, rng);
      const MatrixXf active = random_matrix(s.m, s.n, rng);  // negative, zero and positive entries
      const MatrixXf expected = canonical(a.transpose(), b);
      const MatrixXf gated = (active.array() > 0.0F).select(expected, 0.0F);
      // Room for every path: both transposes, a's alone, none.
      for (const auto& [rows, cols] :
           {std::pair{std::max(s.m, s.k), s.n}, std::pair{s.m, s.k}, std::pair{Index{0}, Index{0}}}) {
        CAPTURE(rows, cols);
        GemmScratch scratch(rows, cols);
        MatrixXf got = MatrixXf::Constant(s.m, s.n, 7.0F);
        product_transposed_lhs(a, b, got, scratch, {}, path);
        CHECK(same_bits(got, expected));
        product_transposed_lhs(a, b, got, scratch, {active.data(), active.outerStride()}, path);
        CHECK(same_bits(got, gated));
      }
    }
  }
}

TEST_CASE("the kernels read and write strided blocks, and a gate of another stride", "[nn][gemm]") {
  // Operands and results that are blocks of larger matrices (column stride > rows), as the
  // MLP's workspace blocks and the parameter vector's weight maps are.
  for (const GemmPath path : supported_paths()) {
    CAPTURE(gemm_path_name(path));
    Rng rng(14);
    const MatrixXf big_a = random_matrix(300, 300, rng), big_b = random_matrix(300, 100, rng);
    const auto a = big_a.block(7, 3, 256, 256);
    const auto b = big_b.block(5, 1, 256, 64);
    MatrixXf target = random_matrix(280, 300, rng), reference = target;
    GemmScratch scratch(256, 64);

    product(a, b, target.block(3, 2, 256, 64), {}, &scratch, path);
    reference.block(3, 2, 256, 64) = canonical(a, b);
    CHECK(same_bits(target, reference));

    product(big_a.block(1, 1, 3, 256), b, target.block(2, 100, 3, 64), {}, &scratch, path);  // a head, along columns
    reference.block(2, 100, 3, 64) = canonical(big_a.block(1, 1, 3, 256), b);
    CHECK(same_bits(target, reference));

    const MatrixXf before = target.block(1, 20, 256, 256);
    product_add_transposed_rhs(b, big_b.block(9, 2, 256, 64), target.block(1, 20, 256, 256), path);
    reference.block(1, 20, 256, 256) = before + canonical(b, big_b.block(9, 2, 256, 64).transpose());
    CHECK(same_bits(target, reference));

    product_transposed_lhs(a, b, target.block(16, 200, 256, 64), scratch, {}, path);
    reference.block(16, 200, 256, 64) = canonical(a.transpose(), b);
    CHECK(same_bits(target, reference));

    const MatrixXf active = random_matrix(256, 70, rng);  // stride 256, the result's 280
    const auto gate = active.leftCols(64);
    product_transposed_lhs(a, b, target.block(16, 200, 256, 64), scratch, {gate.data(), active.outerStride()}, path);
    reference.block(16, 200, 256, 64) = (gate.array() > 0.0F).select(canonical(a.transpose(), b), 0.0F);
    CHECK(same_bits(target, reference));
  }
}

TEST_CASE("AVX2 and AVX-512 give the same bits on the paper's products", "[nn][gemm]") {
  if (!gemm_path_supported(GemmPath::avx512) || !gemm_path_supported(GemmPath::avx2)) {
    WARN("this CPU lacks AVX2 or AVX-512: the two sets are each compared with the canonical loop above");
    return;
  }
  Rng rng(18);
  const MatrixXf w = random_matrix(256, 256, rng), x = random_matrix(256, 64, rng), d = random_matrix(256, 64, rng);
  const MatrixXf head = random_matrix(3, 256, rng);
  GemmScratch scratch(256, 64);
  MatrixXf out[2] = {MatrixXf(256, 64), MatrixXf(256, 64)}, grad[2] = {MatrixXf(256, 256), MatrixXf(256, 256)};
  MatrixXf input[2] = {MatrixXf(256, 64), MatrixXf(256, 64)}, heads[2] = {MatrixXf(3, 64), MatrixXf(3, 64)};
  const GemmPath paths[2] = {GemmPath::avx2, GemmPath::avx512};
  for (int p = 0; p < 2; ++p) {
    product(w, x, out[p], {x.data(), true}, &scratch, paths[p]);
    product_transposed_rhs(d, x, grad[p], paths[p]);
    product_transposed_lhs(w, d, input[p], scratch, {x.data(), x.outerStride()}, paths[p]);
    product(head, x, heads[p], {}, &scratch, paths[p]);
  }
  CHECK(same_bits(out[0], out[1]));
  CHECK(same_bits(grad[0], grad[1]));
  CHECK(same_bits(input[0], input[1]));
  CHECK(same_bits(heads[0], heads[1]));
}

TEST_CASE("the automatic kernel set is the fastest this CPU runs", "[nn][gemm]") {
  const GemmPath chosen = automatic_gemm_path();
  CHECK(gemm_path_supported(chosen));
  if (std::getenv("OTEC_GEMM_KERNELS") == nullptr) {
    if (gemm_path_supported(GemmPath::avx512)) {
      CHECK(chosen == GemmPath::avx512);
    } else if (gemm_path_supported(GemmPath::avx2)) {
      CHECK(chosen == GemmPath::avx2);
    }
  }
}
