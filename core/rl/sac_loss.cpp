#include "core/rl/sac_loss.hpp"

#include <algorithm>
#include <cmath>

#include "core/rl/actor_critic.hpp"
#include "core/rl/gaussian.hpp"

namespace otec {

template <typename Scalar>
SacLoss<Scalar>::SacLoss(const SacNetwork<Scalar>& network, Eigen::Index max_batch)
    : network_(network),
      actor_ws_(network.actor().shape(), max_batch),
      next_actor_ws_(network.actor().shape(), max_batch),
      target_ws_(network.critic().shape(), max_batch),
      q_ws_{{network.critic().shape(), max_batch}, {network.critic().shape(), max_batch}},
      pi_ws_{{network.critic().shape(), max_batch}, {network.critic().shape(), max_batch}},
      data_input_(Matrix::Zero(network.critic().shape().inputs(), max_batch)),
      pi_input_(data_input_),
      next_input_(data_input_),
      pi_actions_(Matrix::Zero(network.action_size(), max_batch)),
      next_actions_(pi_actions_),
      log_probs_(Vector::Zero(max_batch)),
      next_log_probs_(log_probs_),
      backup_(log_probs_),
      target_q_(log_probs_),
      d_q_(Matrix::Zero(1, max_batch)),
      d_input_{data_input_, data_input_},
      d_actor_(Matrix::Zero(2 * network.action_size(), max_batch)) {}

namespace {

template <typename Scalar>
Scalar clipped_log_std(Scalar raw) {
  return std::clamp(raw, static_cast<Scalar>(kSacLogStdMin), static_cast<Scalar>(kSacLogStdMax));
}

}  // namespace

template <typename Scalar>
void SacLoss<Scalar>::sample(const Scalar* params, const Eigen::Ref<const Matrix>& observations,
                             const Eigen::Ref<const Matrix>& noise, MlpWorkspace<Scalar>& ws, Matrix& actions,
                             Vector& log_probs) const {
  const int dims = network_.action_size();
  const auto out = network_.actor().forward(params, observations, ws);
  for (Eigen::Index i = 0; i < observations.cols(); ++i) {
    Scalar mu[kMaxActionSize], log_std[kMaxActionSize], u[kMaxActionSize];
    for (int d = 0; d < dims; ++d) {
      mu[d] = out(d, i);
      log_std[d] = clipped_log_std(out(dims + d, i));
      u[d] = mu[d] + std::exp(log_std[d]) * noise(d, i);
      actions(d, i) = std::tanh(u[d]);
    }
    log_probs[i] = squashed_gaussian_log_prob(u, mu, log_std, dims);
  }
}

template <typename Scalar>
SacLossTerms SacLoss<Scalar>::evaluate(const Scalar* params, const Scalar* target, Scalar log_alpha,
                                       const SacMinibatch<Scalar>& batch, const SacCoefficients& c, Scalar* gradient) {
  const Scalar alpha = std::exp(log_alpha);
  SacLossTerms terms;
  soft_backup(params, target, alpha, batch, c);
  critic_loss(params, batch, gradient, terms);
  const double mean_log_prob = actor_loss(params, alpha, batch, gradient, terms);
  terms.entropy = -mean_log_prob;
  terms.alpha_loss = -static_cast<double>(log_alpha) * (mean_log_prob + c.target_entropy);
  terms.d_log_alpha = -(mean_log_prob + c.target_entropy);
  return terms;
}

// y into backup_, from the targets at ã′ ~ π(·|s′).
template <typename Scalar>
void SacLoss<Scalar>::soft_backup(const Scalar* params, const Scalar* target, Scalar alpha,
                                  const SacMinibatch<Scalar>& batch, const SacCoefficients& c) {
  const Eigen::Index n = batch.observations.cols(), obs = network_.observation_size();
  const auto gamma = static_cast<Scalar>(c.gamma);
  const Mlp<Scalar>& critic = network_.critic();
  sample(params, batch.next_observations, batch.next_noise, next_actor_ws_, next_actions_, next_log_probs_);
  next_input_.topLeftCorner(obs, n) = batch.next_observations;
  next_input_.bottomLeftCorner(network_.action_size(), n) = next_actions_.leftCols(n);
  target_q_.head(n) = critic.forward(target, next_input_.leftCols(n), target_ws_).row(0).transpose();
  const auto target_q2 = critic.forward(target + network_.critic_count(), next_input_.leftCols(n), target_ws_);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Scalar soft_value = std::min(target_q_[i], target_q2(0, i)) - alpha * next_log_probs_[i];
    backup_[i] = batch.rewards[i] + gamma * (Scalar(1) - batch.terminals[i]) * soft_value;
  }
}

// L_Q: each critic on the stored actions, against backup_.
template <typename Scalar>
void SacLoss<Scalar>::critic_loss(const Scalar* params, const SacMinibatch<Scalar>& batch, Scalar* gradient,
                                  SacLossTerms& terms) {
  const Eigen::Index n = batch.observations.cols(), obs = network_.observation_size();
  const auto scale = Scalar(1) / static_cast<Scalar>(n);
  const Mlp<Scalar>& critic = network_.critic();
  data_input_.topLeftCorner(obs, n) = batch.observations;
  data_input_.bottomLeftCorner(network_.action_size(), n) = batch.actions;
  for (int k = 0; k < 2; ++k) {
    const Eigen::Index offset = network_.critic_offset(k);
    const auto q = critic.forward(params + offset, data_input_.leftCols(n), q_ws_[k]);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Scalar error = q(0, i) - backup_[i];
      terms.q_loss += static_cast<double>(Scalar(0.5) * error * error * scale);
      if (k == 0) terms.q_mean += static_cast<double>(q(0, i) * scale);
      d_q_(0, i) = error * scale;
    }
    if (gradient != nullptr) {
      critic.backward(params + offset, data_input_.leftCols(n), d_q_.leftCols(n), q_ws_[k], gradient + offset,
                      GradientWrite::overwrite);
    }
  }
}

// L_π: the critics at the reparameterized ã, whose gradient reaches the actor through ∂Q/∂a.
// Returns mean log π(ã|s).
template <typename Scalar>
double SacLoss<Scalar>::actor_loss(const Scalar* params, Scalar alpha, const SacMinibatch<Scalar>& batch,
                                   Scalar* gradient, SacLossTerms& terms) {
  const Eigen::Index n = batch.observations.cols(), obs = network_.observation_size();
  const auto scale = Scalar(1) / static_cast<Scalar>(n);
  const Mlp<Scalar>& critic = network_.critic();
  sample(params, batch.observations, batch.noise, actor_ws_, pi_actions_, log_probs_);
  pi_input_.topLeftCorner(obs, n) = batch.observations;
  pi_input_.bottomLeftCorner(network_.action_size(), n) = pi_actions_.leftCols(n);
  const auto q1 = critic.forward(params + network_.critic_offset(0), pi_input_.leftCols(n), pi_ws_[0]);
  const auto q2 = critic.forward(params + network_.critic_offset(1), pi_input_.leftCols(n), pi_ws_[1]);
  double sum_log_prob = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    terms.actor_loss += static_cast<double>((alpha * log_probs_[i] - std::min(q1(0, i), q2(0, i))) * scale);
    sum_log_prob += static_cast<double>(log_probs_[i]);
  }
  if (gradient != nullptr) {
    // ∂L_π/∂ã through the smaller critic of each sample (the min's subgradient).
    for (int k = 0; k < 2; ++k) {
      for (Eigen::Index i = 0; i < n; ++i) {
        const bool smaller = k == 0 ? q1(0, i) <= q2(0, i) : q2(0, i) < q1(0, i);
        d_q_(0, i) = smaller ? -scale : Scalar(0);
      }
      critic.backward_input(params + network_.critic_offset(k), d_q_.leftCols(n), pi_ws_[k], d_input_[k].leftCols(n));
    }
    actor_backward(params, alpha, batch, gradient);
  }
  return sum_log_prob / static_cast<double>(n);
}

// ã = tanh(u), u = μ + σε: ∂ log π/∂u_d = 2 tanh(u_d) and ∂ log π/∂log σ_d = −1 + ∂ log π/∂u_d · σ_d ε_d
// (the Gaussian's −½ε² is constant under the reparameterization). log σ's clip passes no gradient
// outside [−20, 2].
template <typename Scalar>
void SacLoss<Scalar>::actor_backward(const Scalar* params, Scalar alpha, const SacMinibatch<Scalar>& batch,
                                     Scalar* gradient) {
  const Eigen::Index n = batch.observations.cols(), obs = network_.observation_size();
  const int dims = network_.action_size();
  const auto scale = Scalar(1) / static_cast<Scalar>(n);
  const auto out = actor_ws_.activations.back().leftCols(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int d = 0; d < dims; ++d) {
      const Scalar a = pi_actions_(d, i);
      const Scalar d_action = d_input_[0](obs + d, i) + d_input_[1](obs + d, i);
      const Scalar d_u = d_action * (Scalar(1) - a * a) + alpha * scale * Scalar(2) * a;
      const Scalar raw = out(dims + d, i);
      const Scalar sigma = std::exp(clipped_log_std(raw));
      const bool inside = raw >= static_cast<Scalar>(kSacLogStdMin) && raw <= static_cast<Scalar>(kSacLogStdMax);
      d_actor_(d, i) = d_u;
      d_actor_(dims + d, i) = inside ? d_u * sigma * batch.noise(d, i) - alpha * scale : Scalar(0);
    }
  }
  network_.actor().backward(params, batch.observations, d_actor_.leftCols(n), actor_ws_, gradient,
                            GradientWrite::overwrite);
}

template class SacLoss<float>;
template class SacLoss<double>;

}  // namespace otec
