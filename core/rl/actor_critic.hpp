#pragma once
// Separate actor and critic MLPs and the Gaussian's state-independent log σ, all in one
// flat parameter vector: [actor | log_std | critic]. One Adam updates all of it (as SB3).
#include <Eigen/Dense>

#include "core/nn/mlp.hpp"
#include "core/rl/policy_view.hpp"
#include "core/rl/ppo_config.hpp"

namespace otec {

// The most controls a plant has (core/env/plant.hpp's kMaxActions): the size of the per-action
// arrays on the stack; a network's own count is its action_size().
constexpr int kMaxActionSize = 4;

template <typename Scalar>
class ActorCritic final : public PolicyView {
 public:
  // `action_size`: the plant's controls (the mean net's outputs and log σ's entries).
  ActorCritic(int observation_size, const NetworkConfig& config, int action_size);

  const Mlp<Scalar>& actor() const { return actor_; }
  const Mlp<Scalar>& critic() const { return critic_; }
  Eigen::Index parameter_count() const override { return critic_offset_ + critic_.shape().parameter_count(); }
  Eigen::Index actor_count() const { return actor_.shape().parameter_count(); }  // mean net only
  Eigen::Index log_std_offset() const { return actor_count(); }
  int action_size() const { return action_size_; }
  Eigen::Index critic_offset() const { return critic_offset_; }
  // The policy's parameters: the mean net and log σ (what EWC regularizes by default).
  Eigen::Index policy_count() const override { return critic_offset_; }
  const ActorCritic<float>* actor_critic() const override;
  // network.distribution: tanh_gaussian (actions are tanh of the Gaussian's samples and mean).
  bool squashed() const { return squashed_; }

  // SB3's init: orthogonal, gain √2 on hidden layers, 0.01 on the mean head, 1 on the value head.
  void initialize(Scalar* params, double log_std_init, Rng& rng) const;

 private:
  Mlp<Scalar> actor_;
  Mlp<Scalar> critic_;
  int action_size_;
  Eigen::Index critic_offset_;
  bool squashed_;
};

extern template class ActorCritic<float>;
extern template class ActorCritic<double>;

}  // namespace otec
