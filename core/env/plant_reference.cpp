#include "core/env/plant_reference.hpp"

#include <algorithm>
#include <array>

namespace otec {
namespace {

double reward_at(const PlantConfig& plant, double warm, double cold, const PlantControls& u, const RewardConfig& w) {
  return plant_reward(plant, evaluate_plant(plant, warm, cold, u), u, w);
}

}  // namespace

PlantOptimum optimal_plant_controls(const PlantConfig& plant, double warm, double cold, const RewardConfig& w) {
  constexpr int kGrid = 11;
  PlantOptimum best{{0.0, 0.0, 0.0}, reward_at(plant, warm, cold, {0.0, 0.0, 0.0}, w)};
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      for (int k = 0; k < kGrid; ++k) {
        const PlantControls u{i / (kGrid - 1.0), j / (kGrid - 1.0), k / (kGrid - 1.0)};
        const double r = reward_at(plant, warm, cold, u, w);
        if (r > best.reward) best = {u, r};
      }
    }
  }
  // Compass search: try ± step along each control, move to any improvement, halve the step when
  // none improves. The objective is smooth but for the kink where the turbine's drop reaches 0,
  // away from any optimum with positive power.
  double step = 0.05;
  while (step > 1e-7) {
    bool moved = false;
    for (int axis = 0; axis < 3; ++axis) {
      for (double sign : {1.0, -1.0}) {
        PlantControls u = best.controls;
        double& x = axis == 0 ? u.warm_flow : (axis == 1 ? u.flash_depth : u.cold_flow);
        x = std::clamp(x + sign * step, 0.0, 1.0);
        const double r = reward_at(plant, warm, cold, u, w);
        if (r > best.reward) {
          best = {u, r};
          moved = true;
        }
      }
    }
    if (!moved) step /= 2.0;
  }
  return best;
}

double mean_random_plant_reward(const PlantConfig& plant, double warm, double cold, const RewardConfig& w) {
  // Gauss–Legendre nodes and weights on [−1, 1].
  static constexpr std::array<double, 8> kNode = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                                  -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                                  0.7966664774136267,  0.9602898564975363};
  static constexpr std::array<double, 8> kWeight = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                                    0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                                    0.2223810344533745, 0.1012285362903763};
  // ∫_a^b g by the rule, as the sum of g(x_i)·w_i over the mapped nodes.
  const auto integrate = [](double a, double b, const auto& g) {
    double sum = 0.0;
    if (b <= a) return sum;
    const double half = (b - a) / 2.0, mid = (a + b) / 2.0;
    for (std::size_t i = 0; i < kNode.size(); ++i) sum += kWeight[i] * g(mid + half * kNode[i]);
    return sum * half;
  };
  // The reward is smooth but for where the turbine's pressure drop reaches zero: for f, p the
  // cold flow q₀ = ε_f Q_w,max f p / (ε_c Q_c,max (1 − p)) (T_k = T_e there, whatever ΔT > 0), and
  // for f the flash depth p₁ = c/(f + c), c = ε_c Q_c,max/(ε_f Q_w,max), where q₀ reaches 1. Each
  // smooth piece gets its own rule.
  const double ratio =
      plant.flash_effectiveness * plant.warm_flow_max / (plant.condenser_effectiveness * plant.cold_flow_max);
  const auto over_cold_flow = [&](double f, double p) {
    const double q0 = p < 1.0 ? std::clamp(ratio * f * p / (1.0 - p), 0.0, 1.0) : 1.0;
    const auto g = [&](double q) {
      const PlantControls u{f, p, q};
      return plant_reward(plant, evaluate_plant(plant, warm, cold, u), u, w);
    };
    return integrate(0.0, q0, g) + integrate(q0, 1.0, g);
  };
  const auto over_flash_depth = [&](double f) {
    const double p1 = f > 0.0 ? 1.0 / (1.0 + ratio * f) : 1.0;
    const auto g = [&](double p) { return over_cold_flow(f, p); };
    return integrate(0.0, p1, g) + integrate(p1, 1.0, g);
  };
  return integrate(0.0, 1.0, over_flash_depth);
}

}  // namespace otec
