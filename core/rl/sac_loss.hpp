#pragma once
// SAC's three losses on one minibatch and their gradients, by hand (arXiv 1812.05905, Eq. 5, 7,
// 18; as Continual World's SAC.get_gradients computes them):
//   y      = r + γ(1 − d)(min(Q̄₁, Q̄₂)(s′, ã′) − α log π(ã′|s′)),   ã′ ~ π(·|s′), Q̄ the targets
//   L_Q    = ½ mean((Q₁(s, a) − y)²) + ½ mean((Q₂(s, a) − y)²)
//   L_π    = mean(α log π(ã|s) − min(Q₁, Q₂)(s, ã)),                ã = tanh(μ + σ·ε)
//   L_α    = −mean(log α · (log π(ã|s) + H̄))
// with α = exp(log α), and y, α in L_π and log π + H̄ in L_α held constant. The noise ε of ã and
// ã′ is an input, so the losses are deterministic functions of the parameters (the
// finite-difference tests rely on it). The gradient vector is the network's flat layout:
// L_π's gradient in the actor's part, L_Q's in the critics'.
#include <Eigen/Dense>

#include "core/rl/sac_network.hpp"

namespace otec {

template <typename Scalar>
struct SacMinibatch {
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  Eigen::Ref<const Matrix> observations;       // obs × B
  Eigen::Ref<const Matrix> actions;            // act × B, as the env received them (in [−1, 1])
  Eigen::Ref<const Vector> rewards;            // B
  Eigen::Ref<const Matrix> next_observations;  // obs × B
  Eigen::Ref<const Vector> terminals;          // B: 1 where s′ is terminal
  Eigen::Ref<const Matrix> noise;              // act × B: ε of ã
  Eigen::Ref<const Matrix> next_noise;         // act × B: ε of ã′
};

struct SacCoefficients {
  double gamma = 0.99;
  double target_entropy = -1.0;  // H̄ (the whole action's, not per control)
};

struct SacLossTerms {
  double q_loss = 0.0;       // L_Q (both critics)
  double actor_loss = 0.0;   // L_π
  double alpha_loss = 0.0;   // L_α
  double entropy = 0.0;      // −mean log π(ã|s): the estimate L_α drives towards H̄
  double q_mean = 0.0;       // mean Q₁(s, a): how large the values have grown
  double d_log_alpha = 0.0;  // ∂L_α/∂log α
};

template <typename Scalar>
class SacLoss {
 public:
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  SacLoss(const SacNetwork<Scalar>& network, Eigen::Index max_batch);

  // The losses at `params` (the flat [actor | Q₁ | Q₂]) with targets `target` ([Q̄₁ | Q̄₂]); writes
  // their gradient to `gradient` (the flat layout) when it is not null.
  SacLossTerms evaluate(const Scalar* params, const Scalar* target, Scalar log_alpha, const SacMinibatch<Scalar>& batch,
                        const SacCoefficients& c, Scalar* gradient);

  // The squashed policy's sample for observations and noise: writes ã = tanh(μ + σε) (act × B) and
  // log π(ã|s) (B); the actor's activations stay in `ws` for a backward pass.
  void sample(const Scalar* params, const Eigen::Ref<const Matrix>& observations, const Eigen::Ref<const Matrix>& noise,
              MlpWorkspace<Scalar>& ws, Matrix& actions, Vector& log_probs) const;

 private:
  void soft_backup(const Scalar* params, const Scalar* target, Scalar alpha, const SacMinibatch<Scalar>& batch,
                   const SacCoefficients& c);
  void critic_loss(const Scalar* params, const SacMinibatch<Scalar>& batch, Scalar* gradient, SacLossTerms& terms);
  double actor_loss(const Scalar* params, Scalar alpha, const SacMinibatch<Scalar>& batch, Scalar* gradient,
                    SacLossTerms& terms);
  void actor_backward(const Scalar* params, Scalar alpha, const SacMinibatch<Scalar>& batch, Scalar* gradient);

  const SacNetwork<Scalar>& network_;
  MlpWorkspace<Scalar> actor_ws_, next_actor_ws_, target_ws_;
  MlpWorkspace<Scalar> q_ws_[2], pi_ws_[2];
  Matrix data_input_, pi_input_, next_input_;  // [obs; action] × B for the three critic passes
  Matrix pi_actions_, next_actions_;
  Vector log_probs_, next_log_probs_, backup_, target_q_;
  Matrix d_q_, d_input_[2], d_actor_;
};

extern template class SacLoss<float>;
extern template class SacLoss<double>;

}  // namespace otec
