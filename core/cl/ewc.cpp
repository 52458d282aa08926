#include "core/cl/ewc.hpp"

#include "core/common/errors.hpp"
#include "core/rl/gaussian.hpp"

namespace otec {

FisherMode parse_fisher_mode(const std::string& name) {
  if (name == "sum") return FisherMode::sum;
  if (name == "replace") return FisherMode::replace;
  if (name == "online") return FisherMode::online;
  if (name == "separate") return FisherMode::separate;
  throw InputError("ewc.fisher: '" + name + "' is not sum, replace, online or separate");
}

Eigen::VectorXf diagonal_fisher(const ActorCritic<float>& network, const Eigen::VectorXf& parameters,
                                const Eigen::MatrixXf& states, Rng& rng, bool include_critic) {
  const Eigen::Index n = states.cols();
  Eigen::VectorXf fisher = Eigen::VectorXf::Zero(parameters.size());
  if (n == 0) return fisher;
  const float* params = parameters.data();
  const float* log_std = params + network.log_std_offset();
  MlpWorkspace<float> actor_ws(network.actor().shape(), n);
  const Eigen::MatrixXf mean = network.actor().forward(params, states, actor_ws);
  // Per-sample ∂ log π/∂μ for a ~ π(·|s); the mean net's squared per-sample gradients are
  // then one backward_squared (Δ∘Δ)(A∘A)ᵀ per layer.
  Eigen::MatrixXf d_mean(kActionSize, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    float action[kActionSize], dmu[kActionSize], dls[kActionSize];
    for (int d = 0; d < kActionSize; ++d)
      action[d] = mean(d, i) + std::exp(log_std[d]) * static_cast<float>(rng.normal());
    gaussian_log_prob_gradient(action, mean.col(i).data(), log_std, kActionSize, dmu, dls);
    for (int d = 0; d < kActionSize; ++d) {
      d_mean(d, i) = dmu[d];
      fisher[network.log_std_offset() + d] += dls[d] * dls[d];
    }
  }
  network.actor().backward_squared(params, states, d_mean, actor_ws, fisher.data());
  if (include_critic) {
    MlpWorkspace<float> critic_ws(network.critic().shape(), n);
    network.critic().forward(params + network.critic_offset(), states, critic_ws);
    network.critic().backward_squared(params + network.critic_offset(), states, Eigen::MatrixXf::Ones(1, n), critic_ws,
                                      fisher.data() + network.critic_offset());
  }
  fisher /= static_cast<float>(n);
  return fisher;
}

Ewc::Ewc(double lambda, const EwcConfig& config)
    : lambda_(lambda), config_(config), mode_(parse_fisher_mode(config.fisher)) {}

double Ewc::penalty(const Eigen::Ref<const Eigen::VectorXf>& parameters) const {
  double total = 0.0;
  for (const auto& a : anchors_) {
    total += (a.fisher.array() * (parameters - a.parameters).array().square()).cast<double>().sum();
  }
  return lambda_ * total;
}

void Ewc::add_gradient(const Eigen::Ref<const Eigen::VectorXf>& parameters, Eigen::Ref<Eigen::VectorXf> gradient) {
  // λ = 0 adds nothing at all, so that PPO+EWC(λ=0) is PPO bit for bit.
  if (lambda_ == 0.0) return;
  const auto scale = static_cast<float>(2.0 * lambda_);
  for (const auto& a : anchors_) gradient.array() += scale * a.fisher.array() * (parameters - a.parameters).array();
}

std::vector<NamedVector> Ewc::state() const {
  std::vector<NamedVector> state;
  for (const EwcAnchor& a : anchors_) {
    state.push_back({std::string(kEwcFisherName), a.fisher});
    state.push_back({std::string(kEwcAnchorName), a.parameters});
  }
  return state;
}

void Ewc::restore(const std::vector<NamedVector>& state) {
  if (state.size() % 2 != 0) throw InputError("checkpoint: EWC state is not pairs of Fisher and anchor");
  std::vector<EwcAnchor> anchors;
  for (std::size_t i = 0; i < state.size(); i += 2) {
    if (state[i].name != kEwcFisherName || state[i + 1].name != kEwcAnchorName ||
        state[i].values.size() != state[i + 1].values.size()) {
      throw InputError("checkpoint: EWC state is not pairs of Fisher and anchor");
    }
    anchors.push_back({state[i].values, state[i + 1].values});
  }
  anchors_ = std::move(anchors);
}

void Ewc::consolidate(const Eigen::VectorXf& task_fisher, const Eigen::VectorXf& parameters) {
  if (mode_ == FisherMode::separate || anchors_.empty()) {
    anchors_.push_back({task_fisher, parameters});
    return;
  }
  EwcAnchor& a = anchors_.front();
  switch (mode_) {
    case FisherMode::sum:
      a.fisher += task_fisher;
      break;
    case FisherMode::replace:
      a.fisher = task_fisher;
      break;
    case FisherMode::online:
      a.fisher = static_cast<float>(config_.online_decay) * a.fisher + task_fisher;
      break;
    case FisherMode::separate:
      break;
  }
  a.parameters = parameters;  // θ* ← parameters after the latest task
}

void Ewc::end_task(const TaskEnd& task) {
  consolidate(
      diagonal_fisher(task.network, task.parameters, task.final_rollout_states, task.rng, config_.regularize_critic),
      task.parameters);
}

}  // namespace otec
