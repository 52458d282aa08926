#pragma once
// PPO as Stable-Baselines3 1.7 runs it (docs/ppo.md): rollouts of n_steps with the unclipped
// action stored and the truncation bootstrap r += γ·V(s_T), GAE, then n_epochs of shuffled
// minibatches: loss, the method's gradient term, global-norm clip, Adam. One agent is one run:
// single-threaded and bit-reproducible from its seed.
#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <functional>
#include <optional>

#include "core/common/rng.hpp"
#include "core/env/otec_env.hpp"
#include "core/env/regime_stream.hpp"
#include "core/life/life_env.hpp"
#include "core/nn/adam.hpp"
#include "core/rl/actor_critic.hpp"
#include "core/rl/learner.hpp"
#include "core/rl/method_hooks.hpp"
#include "core/rl/ppo_loss.hpp"
#include "core/rl/rng_streams.hpp"
#include "core/rl/rollout_buffer.hpp"

namespace otec {

// What one update did, as SB3 logs it under train/: means over every minibatch of every epoch.
struct UpdateStats {
  PpoLossTerms last;     // terms of the last minibatch
  double grad_norm = 0;  // before clipping, last minibatch
  int minibatches = 0;
  double policy_loss = 0, value_loss = 0, entropy = 0, approx_kl = 0, clip_fraction = 0;
  double grad_norm_mean = 0;                     // the global norm before the clip (the method's term included)
  double explained_variance = 0;                 // 1 − Var(returns − values)/Var(returns) over the rollout
  std::array<double, kMaxActionSize> log_std{};  // after the update (the network's action_size() of them)
};

class PpoAgent final : public Learner {
 public:
  // `action_size`: the plant's controls (PlantInfo::action_count).
  PpoAgent(int observation_size, int action_size, const NetworkConfig& network, const PpoConfig& ppo,
           std::uint64_t seed);

  const ActorCritic<float>& network() const { return network_; }
  const NetworkConfig& network_config() const override { return network_config_; }
  const PolicyView& policy_view() const override { return network_; }
  Rng& method_rng() override { return fisher_rng_; }
  const RolloutBuffer* last_rollout() const override { return &buffer_; }
  Eigen::Ref<const Eigen::MatrixXf> last_observations() const override { return buffer_.observations; }
  LearnerKind kind() const override { return LearnerKind::ppo; }
  int observation_size() const override { return static_cast<int>(network_.actor().shape().inputs()); }
  int action_size() const override { return network_.action_size(); }
  Eigen::VectorXf& parameters() override { return params_; }
  const Eigen::VectorXf& parameters() const override { return params_; }
  Adam& optimizer() { return adam_; }
  const RolloutBuffer& buffer() const { return buffer_; }
  Rng& fisher_rng() { return fisher_rng_; }
  Rng& action_rng() { return action_rng_; }
  Rng& minibatch_rng() { return minibatch_rng_; }
  const Rng& fisher_rng() const { return fisher_rng_; }
  const Rng& action_rng() const { return action_rng_; }
  const Rng& minibatch_rng() const { return minibatch_rng_; }
  const Adam& optimizer() const { return adam_; }
  const PpoConfig& config() const { return config_; }

  // Resets the env (SB3 resets at every learn(): a task switch).
  void start_task(Environment& env) override;
  EnvCursor cursor() const override { return {last_obs_, last_episode_start_}; }
  void set_cursor(const EnvCursor& cursor) override {
    last_obs_ = cursor.observation;
    last_episode_start_ = cursor.episode_start;
  }
  void collect_rollout(Environment& env);
  UpdateStats update(MethodHooks* hooks);
  const UpdateStats& last_update() const { return last_update_; }

  // Trains in whole rollouts, calling `after_update` after each rollout's update. `reset`: a
  // new episode first (else the rollouts continue the stream where the last one stopped:
  // gradual shifts).
  void train_task(Environment& env, long timesteps, MethodHooks* hooks, const std::function<void(long)>& after_update,
                  bool reset = true) override;
  long update_steps() const override { return config_.n_steps; }
  std::vector<double> update_quantities(double penalty) const override;

  // The deterministic policy's actions: the mean, or tanh of it for the squashed policy.
  Eigen::MatrixXf deterministic_actions(const Eigen::Ref<const Eigen::MatrixXf>& observations) const override;
  Eigen::MatrixXf deterministic_actions(const Eigen::Ref<const Eigen::MatrixXf>& observations,
                                        const Eigen::VectorXf& parameters) const override;

  // Adam's moments (adam_m, adam_v) and step (adam_step), and the action, minibatch and Fisher
  // streams.
  LearnerState state() const override;
  void restore(const LearnerState& state) override;

 private:
  float value_of(const float* observation);

  PpoConfig config_;
  NetworkConfig network_config_;
  ActorCritic<float> network_;
  Eigen::VectorXf params_;
  Eigen::VectorXf grads_;
  Eigen::VectorXf task_grads_;  // the PPO gradient alone, for methods that observe steps
  Adam adam_;
  Rng action_rng_, minibatch_rng_, fisher_rng_;
  RolloutBuffer buffer_;
  PpoLoss<float> loss_;
  MlpWorkspace<float> step_actor_ws_, step_critic_ws_;  // batch of one, for rollouts
  // For deterministic_actions: kept between calls (the learning curve evaluates after every
  // rollout), grown to the widest batch asked for.
  mutable GrowingWorkspace<float> evaluation_ws_;
  Eigen::MatrixXf step_obs_;
  // Minibatch gathered from the buffer.
  Eigen::MatrixXf mb_obs_, mb_actions_;
  Eigen::VectorXf mb_log_probs_, mb_advantages_, mb_returns_;
  std::vector<std::size_t> order_;
  const float* last_obs_ = nullptr;
  bool last_episode_start_ = true;
  UpdateStats last_update_;
};

}  // namespace otec
