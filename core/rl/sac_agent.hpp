#pragma once
// Soft Actor-Critic (arXiv 1812.05905) as Continual World runs it (continualworld/sac/sac.py):
// each env step stores its transition in the replay buffer; a task's first sac.start_steps
// actions are uniform on the box, the later ones ã ~ π(·|s); from sac.update_after env steps of
// the task on, every sac.update_every steps run as many gradient steps, each on a fresh
// minibatch: L_Q, L_π and L_α on the same parameters (sac_loss.hpp), one Adam each, then the
// Polyak step of the targets. One agent is one run: single-threaded and bit-reproducible from
// its seed.
#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <optional>

#include "core/common/rng.hpp"
#include "core/env/environment.hpp"
#include "core/nn/adam.hpp"
#include "core/rl/actor_critic.hpp"
#include "core/rl/learner.hpp"
#include "core/rl/method_hooks.hpp"
#include "core/rl/replay_buffer.hpp"
#include "core/rl/sac_config.hpp"
#include "core/rl/sac_loss.hpp"
#include "core/rl/sac_network.hpp"

namespace otec {

// What one update block did: means over its gradient steps (train_stats.csv).
struct SacUpdateStats {
  int gradient_steps = 0;
  double q_loss = 0, actor_loss = 0, alpha_loss = 0, entropy = 0, q_mean = 0;
  double alpha = 0;  // after the block
};

class SacAgent final : public Learner, public TransitionLoss {
 public:
  SacAgent(int observation_size, int action_size, const NetworkConfig& network, const SacConfig& sac,
           std::uint64_t seed);

  const SacNetwork<float>& network() const { return network_; }
  const SacConfig& config() const { return config_; }
  LearnerKind kind() const override { return LearnerKind::sac; }
  int observation_size() const override { return network_.observation_size(); }
  int action_size() const override { return network_.action_size(); }
  const NetworkConfig& network_config() const override { return network_config_; }
  const PolicyView& policy_view() const override { return network_; }
  Rng& method_rng() override { return method_rng_; }
  Eigen::VectorXf& parameters() override { return params_; }
  const Eigen::VectorXf& parameters() const override { return params_; }
  Eigen::VectorXf& target_parameters() { return target_; }
  const Eigen::VectorXf& target_parameters() const { return target_; }
  float& log_alpha() { return log_alpha_[0]; }
  float log_alpha() const { return log_alpha_[0]; }
  ReplayBuffer& replay() { return replay_; }
  const ReplayBuffer& replay() const { return replay_; }
  const ReplayBuffer* replay_buffer() const override { return &replay_; }
  TransitionLoss* transition_loss() override { return this; }
  // L_Q + L_π's gradient on `batch` (at most sac.batch_size transitions), noise from the policy-noise stream.
  void gradient(const float* parameters, const TransitionBatch& batch, Eigen::VectorXf& out) override;
  Adam& actor_optimizer() { return actor_adam_; }
  Adam& critic_optimizer() { return critic_adam_; }
  Adam& alpha_optimizer() { return alpha_adam_; }
  Rng& action_rng() { return action_rng_; }
  Rng& minibatch_rng() { return minibatch_rng_; }
  Rng& noise_rng() { return noise_rng_; }
  long task_steps() const { return task_steps_; }
  void set_task_steps(long steps) { task_steps_ = steps; }
  const SacUpdateStats& last_update() const { return last_update_; }

  // A new task: the replay buffer meets it by its policy, the task's step count restarts (the
  // exploration and update_after count from it), and the env starts a new episode.
  void start_task(Environment& env) override;
  // Trains exactly `timesteps` env steps in blocks of update_every (the last may be shorter),
  // calling `after_update` after each block.
  void train_task(Environment& env, long timesteps, MethodHooks* hooks, const std::function<void(long)>& after_update,
                  bool reset = true) override;
  long update_steps() const override { return config_.update_every; }
  Eigen::Ref<const Eigen::MatrixXf> last_observations() const override {
    return block_observations_.leftCols(last_block_);
  }
  std::vector<double> update_quantities(double penalty) const override;
  EnvCursor cursor() const override { return {last_obs_, false}; }
  void set_cursor(const EnvCursor& cursor) override { last_obs_ = cursor.observation; }
  // One gradient step on a minibatch of the buffer (public for the tests).
  void gradient_step(MethodHooks* hooks, SacUpdateStats& stats);

  // tanh(μ(s)) for observations (obs × n), or with other parameters of this network.
  Eigen::MatrixXf deterministic_actions(const Eigen::Ref<const Eigen::MatrixXf>& observations) const override;
  Eigen::MatrixXf deterministic_actions(const Eigen::Ref<const Eigen::MatrixXf>& observations,
                                        const Eigen::VectorXf& parameters) const override;

  // The targets, log α, the three Adams, the replay buffer, the task's step count and the
  // action, minibatch and noise streams.
  LearnerState state() const override;
  void restore(const LearnerState& state) override;

 private:
  void env_step(Environment& env);

  SacConfig config_;
  NetworkConfig network_config_;
  SacNetwork<float> network_;
  Eigen::VectorXf params_, target_, grads_;
  Eigen::VectorXf task_grads_;                  // the losses' gradient alone, for a method that observes steps (SI)
  Eigen::VectorXf log_alpha_, log_alpha_grad_;  // one entry each
  Adam actor_adam_, critic_adam_, alpha_adam_;
  Rng action_rng_, minibatch_rng_, noise_rng_, method_rng_;
  ReplayBuffer replay_;
  SacLoss<float> loss_;
  SacLoss<float> reference_loss_;  // a method's (A-GEM's), so the update's workspaces stay as they were
  TransitionBatch batch_;
  Eigen::MatrixXf noise_, next_noise_;
  MlpWorkspace<float> step_ws_;  // batch of one, for acting
  Eigen::MatrixXf step_obs_;
  Eigen::MatrixXf block_observations_;  // obs × update_every: what the last block acted on
  Eigen::Index last_block_ = 0;
  mutable GrowingWorkspace<float> evaluation_ws_;
  const float* last_obs_ = nullptr;
  long task_steps_ = 0;
  SacUpdateStats last_update_;
};

}  // namespace otec
