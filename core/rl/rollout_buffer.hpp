#pragma once
// One rollout of n_steps transitions, stored as SB3's RolloutBuffer stores them (the
// unclipped action, its log-probability, the value estimate, the episode-start flag).
#include <Eigen/Dense>

namespace otec {

struct RolloutBuffer {
  RolloutBuffer(Eigen::Index observation_size, Eigen::Index action_size, Eigen::Index steps);

  Eigen::MatrixXf observations;  // obs × steps
  Eigen::MatrixXf actions;       // act × steps, before clipping
  Eigen::VectorXf rewards;       // with γ·V(s_T) added on truncation
  Eigen::VectorXf episode_starts;
  Eigen::VectorXf values;
  Eigen::VectorXf log_probs;
  Eigen::VectorXf advantages;
  Eigen::VectorXf returns;
  Eigen::Index size() const { return rewards.size(); }
};

// SB3's compute_returns_and_advantage: GAE(γ, λ) backwards over the buffer, bootstrapping
// from `last_value` unless the last step ended an episode (`last_done`).
void compute_gae(RolloutBuffer& buffer, float last_value, bool last_done, double gamma, double gae_lambda);

}  // namespace otec
