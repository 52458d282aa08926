#pragma once
// The PPO loss of one minibatch and its gradient, written out by hand:
//   L = −mean(min(r·Â, clip(r, 1−ε, 1+ε)·Â)) + ent_coef·(−mean H) + vf_coef·mean((R − V)²)
// with r = exp(log π(a|s) − log π_old(a|s)) (Eq. 9–10) and Â normalized within the
// minibatch (unbiased std + 1e-8), as SB3 1.7 PPO.train() computes it. H is the Gaussian's
// closed form; for the tanh-squashed policy, which has none, −mean log π(a|s) over the
// minibatch's actions (SB3's and SAC's estimate).
#include <Eigen/Dense>
#include <limits>

#include "core/rl/actor_critic.hpp"

namespace otec {

template <typename Scalar>
struct PpoMinibatch {
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  Eigen::Ref<const Matrix> observations;  // obs × B
  Eigen::Ref<const Matrix> actions;       // act × B, unclipped
  Eigen::Ref<const Vector> old_log_probs;
  Eigen::Ref<const Vector> advantages;  // raw GAE advantages; normalized here
  Eigen::Ref<const Vector> returns;
};

struct PpoCoefficients {
  double clip_range = 0.2;
  double vf_coef = 0.5;
  double ent_coef = 0.0;
  bool normalize_advantage = true;
  bool value = true;  // the critic's loss and gradient too (A-GEM's reference wants the actor's loss alone)
  // Cap on log π − log π_old. PPO's own minibatches never come near it (their ratios stay within a
  // few ε of 1); A-GEM's reference loss on transitions of earlier tasks can meet ratios that
  // overflow a float, and only the direction of its gradient is used.
  double max_log_ratio = std::numeric_limits<double>::infinity();
};

struct PpoLossTerms {
  double policy_loss = 0.0;
  double value_loss = 0.0;
  double entropy_loss = 0.0;
  double total = 0.0;
  double clip_fraction = 0.0;
  double approx_kl = 0.0;  // mean((r − 1) − log r): SB3's estimate of KL(π_old ‖ π)
};

template <typename Scalar>
class PpoLoss {
 public:
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  PpoLoss(const ActorCritic<Scalar>& network, Eigen::Index max_batch);

  // Loss of the minibatch; adds its gradient to `gradient` (the full flat vector) if not null,
  // or writes it there under GradientWrite::overwrite (no zeroing needed first).
  PpoLossTerms evaluate(const Scalar* params, const PpoMinibatch<Scalar>& batch, const PpoCoefficients& c,
                        Scalar* gradient, GradientWrite write = GradientWrite::add);

 private:
  const ActorCritic<Scalar>& network_;
  MlpWorkspace<Scalar> actor_ws_, critic_ws_;
  Matrix d_mean_;   // act × max_batch
  Matrix d_value_;  // 1 × max_batch
};

extern template class PpoLoss<float>;
extern template class PpoLoss<double>;

}  // namespace otec
