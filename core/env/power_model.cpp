#include "core/env/power_model.hpp"

#include "core/common/errors.hpp"

namespace otec {

ActionMap parse_action_map(const std::string& name) {
  if (name == "affine") return ActionMap::affine;
  if (name == "abs") return ActionMap::abs;
  throw InputError("env.action_map: '" + name + "' is not affine or abs");
}

Controls oracle_controls(double dt_hat, double pumping_loss, const RewardConfig& w) {
  // With f ≥ 0 the power grows with τ, so τ = 1; p only costs (β ≥ 0) or is neutral, so p = 0
  // unless a negative β rewards pressure. The objective in f is then a concave parabola.
  const double pressure = w.pressure_penalty < 0 ? 1.0 : 0.0;
  const double flow = std::clamp((dt_hat - w.flow_penalty) / (2.0 * pumping_loss), 0.0, 1.0);
  return {flow, pressure, 1.0};
}

double oracle_reward(double dt_hat, double pumping_loss, const RewardConfig& w) {
  return reward(dt_hat, oracle_controls(dt_hat, pumping_loss, w), pumping_loss, w);
}

double random_reward(double dt_hat, double pumping_loss, const RewardConfig& w) {
  return dt_hat / 4.0 - pumping_loss / 3.0 - w.flow_penalty / 2.0 - w.pressure_penalty / 2.0;
}

}  // namespace otec
