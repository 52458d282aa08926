#include "core/rl/rollout_buffer.hpp"

namespace otec {

RolloutBuffer::RolloutBuffer(Eigen::Index observation_size, Eigen::Index action_size, Eigen::Index steps)
    : observations(Eigen::MatrixXf::Zero(observation_size, steps)),
      actions(Eigen::MatrixXf::Zero(action_size, steps)),
      rewards(Eigen::VectorXf::Zero(steps)),
      episode_starts(Eigen::VectorXf::Zero(steps)),
      values(Eigen::VectorXf::Zero(steps)),
      log_probs(Eigen::VectorXf::Zero(steps)),
      advantages(Eigen::VectorXf::Zero(steps)),
      returns(Eigen::VectorXf::Zero(steps)) {}

void compute_gae(RolloutBuffer& b, float last_value, bool last_done, double gamma, double gae_lambda) {
  const auto g = static_cast<float>(gamma), lambda = static_cast<float>(gae_lambda);
  float last_gae = 0.0f;
  for (Eigen::Index step = b.size(); step-- > 0;) {
    float next_non_terminal = 0.0f, next_value = 0.0f;
    if (step == b.size() - 1) {
      next_non_terminal = last_done ? 0.0f : 1.0f;
      next_value = last_value;
    } else {
      next_non_terminal = 1.0f - b.episode_starts[step + 1];
      next_value = b.values[step + 1];
    }
    const float delta = b.rewards[step] + g * next_value * next_non_terminal - b.values[step];
    last_gae = delta + g * lambda * next_non_terminal * last_gae;
    b.advantages[step] = last_gae;
  }
  b.returns = b.advantages + b.values;
}

}  // namespace otec
