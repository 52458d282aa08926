// GAE against a hand-worked example; Adam and gradient clipping against hand computation;
// Adam's fast step against its definition, bit for bit.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <random>

#include "core/nn/adam.hpp"
#include "core/rl/rollout_buffer.hpp"

using namespace otec;

TEST_CASE("GAE: a 5-step rollout with an episode boundary inside", "[rl][gae]") {
  RolloutBuffer b(1, 1, 5);
  b.rewards << 1, 2, 3, 4, 5;
  b.values << 0.5f, 1, 1.5f, 2, 2.5f;
  b.episode_starts << 1, 0, 0, 1, 0;  // the episode truncated after step 2
  compute_gae(b, 3.0f, false, 0.9, 0.8);
  // By hand, backwards: δ4 = 5 + 0.9·3 − 2.5 = 5.2; A4 = 5.2
  // δ3 = 4 + 0.9·2.5 − 2 = 4.25; A3 = 4.25 + 0.72·5.2 = 7.994
  // step 2 ends its episode: δ2 = 3 − 1.5 = 1.5; A2 = 1.5
  // δ1 = 2 + 0.9·1.5 − 1 = 2.35; A1 = 2.35 + 0.72·1.5 = 3.43
  // δ0 = 1 + 0.9·1 − 0.5 = 1.4; A0 = 1.4 + 0.72·3.43 = 3.8696
  const float expected[5] = {3.8696f, 3.43f, 1.5f, 7.994f, 5.2f};
  for (int i = 0; i < 5; ++i) {
    CHECK(b.advantages[i] == Approx(expected[i]).epsilon(1e-6));
    CHECK(b.returns[i] == Approx(expected[i] + b.values[i]).epsilon(1e-6));
  }
  compute_gae(b, 3.0f, true, 0.9, 0.8);  // the last step ended an episode: no bootstrap
  CHECK(b.advantages[4] == Approx(2.5f));
  CHECK(b.advantages[3] == Approx(4.25f + 0.72f * 2.5f));
}

TEST_CASE("Adam: two steps computed by hand (PyTorch's rule, eps outside the root)", "[nn][adam]") {
  Adam adam({0.1, 0.9, 0.999, 1e-5}, 2);
  Eigen::VectorXf p(2), g(2);
  p << 1.0f, -2.0f;
  g << 0.5f, -0.1f;
  adam.step(p, g);
  // Step 1: m̂ = g, v̂ = g², so the step is lr·g/(|g| + eps).
  CHECK(p[0] == Approx(1.0 - 0.1 * 0.5 / (0.5 + 1e-5)).epsilon(1e-6));
  CHECK(p[1] == Approx(-2.0 + 0.1 * 0.1 / (0.1 + 1e-5)).epsilon(1e-6));
  g << -0.2f, 0.3f;
  const Eigen::Vector2f before = p;
  adam.step(p, g);
  for (int i = 0; i < 2; ++i) {
    const double g1 = i == 0 ? 0.5 : -0.1, g2 = i == 0 ? -0.2 : 0.3;
    const double m = 0.9 * (0.1 * g1) + 0.1 * g2;
    const double v = 0.999 * (0.001 * g1 * g1) + 0.001 * g2 * g2;
    const double step = 0.1 / (1 - 0.81) * m / (std::sqrt(v) / std::sqrt(1 - 0.999 * 0.999) + 1e-5);
    CHECK(p[i] == Approx(before[i] - step).epsilon(1e-5));
  }
  CHECK(adam.step_count() == 2);
}

TEST_CASE("gradient clipping scales to the max norm as clip_grad_norm_ does", "[nn][adam]") {
  Eigen::VectorXf g(2);
  g << 3.0f, 4.0f;
  CHECK(clip_grad_norm(g, 0.5f) == Approx(5.0f));
  CHECK(g.norm() == Approx(0.5f).epsilon(1e-5));
  CHECK(g[0] / g[1] == Approx(0.75f));
  g << 0.03f, 0.04f;
  clip_grad_norm(g, 0.5f);
  CHECK(g[0] == 0.03f);
  CHECK(g[1] == 0.04f);
}

namespace {

// The definition Adam::step must reproduce: clip the whole gradient in place, then PyTorch's
// rule over the whole vector (no blocks, no kernel): each moment β·m + (1 − β)·g as one fused
// multiply-add of g, and the parameters as one Eigen expression (exact √).
void reference_step(const AdamConfig& config, std::int64_t t, Eigen::Ref<Eigen::VectorXf> params, Eigen::VectorXf& m,
                    Eigen::VectorXf& v, Eigen::VectorXf g, float grad_scale) {
  if (grad_scale != 1.0F) g *= grad_scale;
  const auto b1 = static_cast<float>(config.beta1), b2 = static_cast<float>(config.beta2);
  const double bias1 = 1.0 - std::pow(config.beta1, static_cast<double>(t));
  const double bias2 = 1.0 - std::pow(config.beta2, static_cast<double>(t));
  const auto step_size = static_cast<float>(config.learning_rate / bias1);
  const auto root_bias2 = static_cast<float>(std::sqrt(bias2));
  for (Eigen::Index i = 0; i < g.size(); ++i) {
    m[i] = std::fma(g[i], 1.0F - b1, b1 * m[i]);
    v[i] = std::fma(g[i] * g[i], 1.0F - b2, b2 * v[i]);
  }
  params.array() -= step_size * m.array() / (v.array().sqrt() / root_bias2 + static_cast<float>(config.eps));
}

bool same_bits(const Eigen::Ref<const Eigen::VectorXf>& a, const Eigen::Ref<const Eigen::VectorXf>& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(float) * static_cast<std::size_t>(a.size())) == 0;
}

}  // namespace

TEST_CASE("Adam's step has the floats of clipping in place and the whole-vector expressions, bit for bit",
          "[nn][adam]") {
  const AdamConfig config{3e-4, 0.9, 0.999, 1e-5};
  // Sizes: one packet, a packet and a float, a tail, the paper's networks (135,427
  // parameters); storage aligned, and parameters one float off alignment; every kernel set.
  const Eigen::Index size = GENERATE(Eigen::Index{16}, Eigen::Index{17}, Eigen::Index{4096 + 37}, Eigen::Index{135427});
  const int offset = GENERATE(0, 1);
  const float grad_scale = GENERATE(1.0F, 0.37F);
  const GemmPath path = GENERATE(GemmPath::scalar, GemmPath::avx2, GemmPath::avx512);
  if (!gemm_path_supported(path)) return;
  CAPTURE(size, offset, grad_scale, gemm_path_name(path));
  std::mt19937 rng(7);
  std::normal_distribution<float> normal(0.0F, 1.0F);
  Eigen::VectorXf storage(size + 1), expected_m = Eigen::VectorXf::Zero(size), expected_v = expected_m;
  for (auto& x : storage) x = normal(rng);
  Eigen::Map<Eigen::VectorXf> params(storage.data() + offset, size);
  Eigen::VectorXf expected = params;
  Adam adam(config, size, path);
  for (std::int64_t t = 1; t <= 3; ++t) {
    Eigen::VectorXf g(size);
    for (auto& x : g) x = 1e-2F * normal(rng);
    g[0] = 0.0F;  // a zero second moment
    adam.step(params, g, grad_scale);
    // The reference runs on storage with the parameters' own alignment.
    Eigen::VectorXf shifted(size + 1);
    shifted.segment(offset, size) = expected;
    reference_step(config, t, shifted.segment(offset, size), expected_m, expected_v, g, grad_scale);
    expected = shifted.segment(offset, size);
    REQUIRE(same_bits(adam.first_moment(), expected_m));
    REQUIRE(same_bits(adam.second_moment(), expected_v));
    REQUIRE(same_bits(params, expected));
  }
}
