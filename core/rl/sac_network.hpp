#pragma once
// SAC's networks in one flat parameter vector [actor | Q₁ | Q₂], so the continual-learning
// methods see one vector as they do PPO's: the actor maps an observation to the mean and log σ
// of a Gaussian (state-dependent σ, log σ clipped to [−20, 2] as Continual World's MlpActor),
// whose samples are squashed by tanh; each critic maps (observation, action) to Q. The target
// critics are a second vector of the critics' length.
#include <Eigen/Dense>

#include "core/common/rng.hpp"
#include "core/nn/mlp.hpp"
#include "core/rl/policy_view.hpp"
#include "core/rl/ppo_config.hpp"

namespace otec {

constexpr double kSacLogStdMin = -20.0, kSacLogStdMax = 2.0;

template <typename Scalar>
class SacNetwork final : public PolicyView {
 public:
  SacNetwork(int observation_size, const NetworkConfig& config, int action_size);

  const Mlp<Scalar>& actor() const { return actor_; }    // obs → [μ; log σ] (2·actions rows)
  const Mlp<Scalar>& critic() const { return critic_; }  // [obs; action] → Q (both critics' shape)
  int observation_size() const { return observation_size_; }
  int action_size() const { return action_size_; }
  Eigen::Index actor_count() const { return actor_.shape().parameter_count(); }
  Eigen::Index critic_count() const { return critic_.shape().parameter_count(); }  // one critic
  // Where critic k (0 or 1) starts in the flat vector; in the target vector it starts at k·critic_count().
  Eigen::Index critic_offset(int k) const { return actor_count() + k * critic_count(); }
  Eigen::Index parameter_count() const override { return actor_count() + 2 * critic_count(); }
  Eigen::Index policy_count() const override { return actor_count(); }  // the actor: μ and log σ
  const SacNetwork<float>* sac_network() const override;

  // Glorot-uniform weights and zero biases (Keras's Dense defaults, which Continual World uses).
  void initialize(Scalar* params, Rng& rng) const;

 private:
  int observation_size_, action_size_;
  Mlp<Scalar> actor_, critic_;
};

// The actor's Gaussian at states (obs × n), as SAC acts with it: μ and log σ (act × n), log σ
// clipped to [−20, 2]; `inside` is 1 where the raw log σ is within the clip (its gradient reaches
// the actor) and 0 where the clip holds. The activations stay in `ws` for a backward pass.
struct SacGaussian {
  Eigen::MatrixXf mean, log_std, inside;
};
SacGaussian sac_gaussian(const SacNetwork<float>& network, const float* params,
                         const Eigen::Ref<const Eigen::MatrixXf>& states, MlpWorkspace<float>& ws);

// [observations; actions], column by column: a critic's input.
Eigen::MatrixXf critic_inputs(const Eigen::Ref<const Eigen::MatrixXf>& observations,
                              const Eigen::Ref<const Eigen::MatrixXf>& actions);

extern template class SacNetwork<float>;
extern template class SacNetwork<double>;

}  // namespace otec
