#include "core/env/otec_env.hpp"

#include "core/common/errors.hpp"

namespace otec {

RegimeSplit make_split(const Regime& regime, Split split) {
  const std::vector<Sample>& samples = split == Split::train ? regime.train : regime.eval;
  RegimeSplit out;
  out.regime = regime.config.name;
  out.reward = regime.config.reward;
  out.observations.resize(static_cast<Eigen::Index>(kFeatureCount), static_cast<Eigen::Index>(samples.size()));
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Features z = regime.standardization.apply(samples[i].raw);
    for (std::size_t k = 0; k < kFeatureCount; ++k) {
      out.observations(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(i)) = static_cast<float>(z[k]);
    }
    out.dt_hat.push_back(samples[i].dt_hat);
  }
  return out;
}

OtecEnv::OtecEnv(const RegimeSplit& split, const EnvConfig& config)
    : split_(split), map_(parse_action_map(config.action_map)), pumping_loss_(config.pumping_loss) {
  if (split.length() < 1) throw RunError("regime " + split.regime + ": empty split");
}

const float* OtecEnv::reset() { return seek(0); }

const float* OtecEnv::seek(Eigen::Index position) {
  t_ = position;
  return split_.observations.col(t_).data();
}

StepResult OtecEnv::step(const float* action) {
  StepResult r;
  const auto t = static_cast<std::size_t>(t_);
  r.info.dt_hat = split_.dt_hat[t];
  r.info.controls = controls_from_action(action, map_);
  r.info.power = power(r.info.dt_hat, r.info.controls, pumping_loss_);
  r.reward = reward(r.info.dt_hat, r.info.controls, pumping_loss_, split_.reward);
  if (t_ + 1 < split_.length()) {
    ++t_;
  } else {
    r.truncated = true;
  }
  r.observation = split_.observations.col(t_).data();
  return r;
}

double mean_reward(const RegimeSplit& split, const Eigen::Ref<const Eigen::MatrixXf>& actions,
                   const EnvConfig& config) {
  const ActionMap map = parse_action_map(config.action_map);
  double sum = 0.0;
  for (Eigen::Index t = 0; t < split.length(); ++t) {
    const Controls u = controls_from_action(actions.col(t).data(), map);
    sum += reward(split.dt_hat[static_cast<std::size_t>(t)], u, config.pumping_loss, split.reward);
  }
  return sum / static_cast<double>(split.length());
}

double mean_oracle_reward(const RegimeSplit& split, const EnvConfig& config) {
  double sum = 0.0;
  for (double dt : split.dt_hat) sum += oracle_reward(dt, config.pumping_loss, split.reward);
  return sum / static_cast<double>(split.length());
}

double mean_random_reward(const RegimeSplit& split, const EnvConfig& config) {
  double sum = 0.0;
  for (double dt : split.dt_hat) sum += random_reward(dt, config.pumping_loss, split.reward);
  return sum / static_cast<double>(split.length());
}

}  // namespace otec
