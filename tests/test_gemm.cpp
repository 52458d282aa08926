// The kernels of core/nn/gemm against the Eigen expressions they stand for, bit for bit:
// the shapes of the paper's networks (256-wide layers, minibatches of 64, evaluation splits),
// several depth blocks, Eigen's one-packet row panel, strided operands, and the shapes that
// fall back to Eigen. A kernel that summed in any other order would differ in the last bits.
#include <catch2/catch.hpp>
#include <cstring>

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

struct Shape {
  Index m, n, k;  // result m × n, depth k
};

// m × n × k cases: the paper's (forward 256×64×256, first layer ×4, heads ×3), an
// evaluation split of 884, several depth blocks (k ≥ 1000 > Eigen's kc here), row chunks
// (Eigen's mc < m), 2- and 1-packet row panels, 4-column tails, single columns (Eigen's GEMV:
// chunks of 16 columns, or 4 for tall matrices, or one chunk below 128 columns), results of
// 2 and 3 rows (Eigen's one-row-at-a-time kernel: depths with and without 16-, 4- and 1-step
// remainders, several depth blocks, column counts not a multiple of 16), and shapes that
// fall back (m % 16 beyond 3 rows, n % 4, row vectors, tiny). The heads' input gradients
// (depth 3 and 1) and 96 × 32 × 80 take the transposed product's direct path.
const Shape kShapes[] = {
    {256, 64, 256},  {256, 64, 4},  {256, 884, 256}, {64, 64, 64},   {16, 8, 300},  {112, 12, 137}, {128, 20, 9},
    {1024, 64, 256}, {48, 4, 1},    {256, 60, 512},  {3, 64, 256},   {1, 64, 256},  {256, 1, 256},  {255, 64, 256},
    {256, 63, 256},  {16, 4, 2},    {32, 256, 64},   {256, 256, 64}, {256, 4, 64},  {2000, 8, 33},  {256, 64, 1000},
    {64, 16, 2000},  {64, 32, 300}, {256, 1, 4},     {512, 1, 130},  {16, 1, 1000}, {8016, 1, 130}, {16, 1, 3},
    {80, 1, 127},    {3, 256, 64},  {2, 64, 300},    {3, 64, 5000},  {3, 20, 37},   {2, 4, 19},     {3, 12, 5},
    {3, 8, 1001},    {2, 36, 2050}, {256, 64, 3},    {256, 64, 1},   {96, 32, 80}};

}  // namespace

TEST_CASE("product equals Eigen's a * b bit for bit", "[nn][gemm]") {
  Rng rng(11);
  for (const Shape& s : kShapes) {
    CAPTURE(s.m, s.n, s.k);
    const MatrixXf a = random_matrix(s.m, s.k, rng), b = random_matrix(s.k, s.n, rng);
    MatrixXf expected(s.m, s.n), got = MatrixXf::Constant(s.m, s.n, 7.0F);  // = must overwrite
    expected.noalias() = a * b;
    product(a, b, got);
    CHECK(same_bits(got, expected));
  }
}

TEST_CASE("product with a bias and ReLU epilogue equals Eigen's three passes bit for bit", "[nn][gemm]") {
  Rng rng(16);
  for (const Shape& s : kShapes) {
    CAPTURE(s.m, s.n, s.k);
    const MatrixXf a = random_matrix(s.m, s.k, rng), b = random_matrix(s.k, s.n, rng);
    const Eigen::VectorXf bias = random_matrix(s.m, 1, rng);
    for (const bool relu : {false, true}) {
      MatrixXf expected(s.m, s.n), got(s.m, s.n);
      expected.noalias() = a * b;
      expected.colwise() += bias;
      if (relu) expected = expected.cwiseMax(0.0F);
      product(a, b, got, {bias.data(), relu});
      CHECK(same_bits(got, expected));
    }
  }
}

TEST_CASE("product_add_transposed_rhs and product_transposed_rhs equal Eigen's c += a * b.transpose() bit for bit",
          "[nn][gemm]") {
  Rng rng(12);
  for (const Shape& s : kShapes) {
    CAPTURE(s.m, s.n, s.k);
    const MatrixXf a = random_matrix(s.m, s.k, rng), b = random_matrix(s.n, s.k, rng);
    const MatrixXf before = random_matrix(s.m, s.n, rng);
    MatrixXf added = before, expected_added = before;  // accumulates onto what is there
    expected_added.noalias() += a * b.transpose();
    product_add_transposed_rhs(a, b, added);
    CHECK(same_bits(added, expected_added));
    MatrixXf expected_written = MatrixXf::Zero(s.m, s.n), written = before;  // `before` is never read
    expected_written.noalias() += a * b.transpose();
    product_transposed_rhs(a, b, written);
    CHECK(same_bits(written, expected_written));
  }
}

TEST_CASE("product_transposed_lhs equals Eigen's a.transpose() * b bit for bit", "[nn][gemm]") {
  Rng rng(13);
  for (const Shape& s : kShapes) {
    CAPTURE(s.m, s.n, s.k);
    const MatrixXf a = random_matrix(s.k, s.m, rng), b = random_matrix(s.k, s.n, rng);
    GemmScratch scratch(std::max(s.m, s.k), s.n);
    MatrixXf expected(s.m, s.n), got = MatrixXf::Constant(s.m, s.n, 7.0F);
    expected.noalias() = a.transpose() * b;
    product_transposed_lhs(a, b, got, scratch);
    CHECK(same_bits(got, expected));
  }
}

TEST_CASE("product_transposed_lhs with a ReLU gate equals Eigen's product and select bit for bit", "[nn][gemm]") {
  Rng rng(17);
  for (const Shape& s : kShapes) {
    CAPTURE(s.m, s.n, s.k);
    const MatrixXf a = random_matrix(s.k, s.m, rng), b = random_matrix(s.k, s.n, rng);
    const MatrixXf active = random_matrix(s.m, s.n, rng);  // negative, zero and positive entries
    GemmScratch scratch(std::max(s.m, s.k), s.n);
    MatrixXf expected(s.m, s.n), got(s.m, s.n);
    expected.noalias() = a.transpose() * b;
    expected = (active.array() > 0.0F).select(expected, 0.0F);
    product_transposed_lhs(a, b, got, scratch, {active.data(), active.outerStride()});
    CHECK(same_bits(got, expected));
  }
}

TEST_CASE("the kernels read and write strided blocks as Eigen does", "[nn][gemm]") {
  // Operands and results that are blocks of larger matrices (column stride > rows), as the
  // MLP's workspace blocks and the parameter vector's weight maps are.
  Rng rng(14);
  const MatrixXf big_a = random_matrix(300, 300, rng), big_b = random_matrix(300, 100, rng);
  const auto a = big_a.block(7, 3, 256, 256);
  const auto b = big_b.block(5, 1, 256, 64);
  MatrixXf target = random_matrix(280, 300, rng), reference = target;

  product(a, b, target.block(3, 2, 256, 64));
  reference.block(3, 2, 256, 64).noalias() = a * b;
  CHECK(same_bits(target, reference));

  product_add_transposed_rhs(b, big_b.block(9, 2, 256, 64), target.block(1, 20, 256, 256));
  reference.block(1, 20, 256, 256).noalias() += b * big_b.block(9, 2, 256, 64).transpose();
  CHECK(same_bits(target, reference));

  GemmScratch scratch(256, 64);
  product_transposed_lhs(a, b, target.block(16, 200, 256, 64), scratch);
  reference.block(16, 200, 256, 64).noalias() = a.transpose() * b;
  CHECK(same_bits(target, reference));
}

TEST_CASE("product_transposed_lhs with too small a scratch still computes Eigen's result", "[nn][gemm]") {
  Rng rng(15);
  const MatrixXf a = random_matrix(256, 256, rng), b = random_matrix(256, 64, rng);
  GemmScratch scratch(16, 16);
  MatrixXf expected(256, 64), got(256, 64);
  expected.noalias() = a.transpose() * b;
  product_transposed_lhs(a, b, got, scratch);
  CHECK(same_bits(got, expected));
}
