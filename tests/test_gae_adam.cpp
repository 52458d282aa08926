// GAE against a hand-worked example; Adam and gradient clipping against hand computation.
#include <catch2/catch.hpp>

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
