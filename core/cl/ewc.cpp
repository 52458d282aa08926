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

namespace {

// The critic's importance (∂V/∂φ)² summed over the states, both estimates' (V is not sampled).
void add_critic_importance(const ActorCritic<float>& network, const float* params, const Eigen::MatrixXf& states,
                           Eigen::VectorXf& fisher) {
  MlpWorkspace<float> critic_ws(network.critic().shape(), states.cols());
  network.critic().forward(params + network.critic_offset(), states, critic_ws);
  network.critic().backward_squared(params + network.critic_offset(), states, Eigen::MatrixXf::Ones(1, states.cols()),
                                    critic_ws, fisher.data() + network.critic_offset());
}

}  // namespace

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
  const int actions = network.action_size();
  Eigen::MatrixXf d_mean(actions, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    float action[kMaxActionSize], dmu[kMaxActionSize], dls[kMaxActionSize];
    for (int d = 0; d < actions; ++d) action[d] = mean(d, i) + std::exp(log_std[d]) * static_cast<float>(rng.normal());
    gaussian_log_prob_gradient(action, mean.col(i).data(), log_std, actions, dmu, dls);
    for (int d = 0; d < actions; ++d) {
      d_mean(d, i) = dmu[d];
      fisher[network.log_std_offset() + d] += dls[d] * dls[d];
    }
  }
  network.actor().backward_squared(params, states, d_mean, actor_ws, fisher.data());
  if (include_critic) add_critic_importance(network, params, states, fisher);
  fisher /= static_cast<float>(n);
  return fisher;
}

Eigen::VectorXf analytic_fisher(const ActorCritic<float>& network, const Eigen::VectorXf& parameters,
                                const Eigen::MatrixXf& states, bool include_critic) {
  const Eigen::Index n = states.cols();
  Eigen::VectorXf fisher = Eigen::VectorXf::Zero(parameters.size());
  if (n == 0) return fisher;
  const float* params = parameters.data();
  const float* log_std = params + network.log_std_offset();
  MlpWorkspace<float> actor_ws(network.actor().shape(), n);
  network.actor().forward(params, states, actor_ws);
  // Per action dimension, one backward of ∂μ_d/σ_d (the forward's activations stay in the
  // workspace): its squared per-sample gradients summed over d give Σ_d (∂μ_d/∂θ)²/σ_d² (the
  // cross terms vanish in expectation over a).
  const int actions = network.action_size();
  for (int d = 0; d < actions; ++d) {
    Eigen::MatrixXf d_mean = Eigen::MatrixXf::Zero(actions, n);
    d_mean.row(d).setConstant(std::exp(-log_std[d]));
    network.actor().backward_squared(params, states, d_mean, actor_ws, fisher.data());
    fisher[network.log_std_offset() + d] = 2.0F * static_cast<float>(n);  // E[((a−μ)²/σ² − 1)²] = 2
  }
  if (include_critic) add_critic_importance(network, params, states, fisher);
  fisher /= static_cast<float>(n);
  return fisher;
}

namespace {

// Each critic's importance (∂Q_k(s, a)/∂φ_k)² summed over the transitions.
void add_sac_critic_importance(const SacNetwork<float>& network, const float* params, const TransitionBatch& sample,
                               Eigen::VectorXf& fisher) {
  const Eigen::MatrixXf inputs = critic_inputs(sample.observations, sample.actions);
  const Eigen::MatrixXf ones = Eigen::MatrixXf::Ones(1, inputs.cols());
  MlpWorkspace<float> ws(network.critic().shape(), inputs.cols());
  for (int k = 0; k < 2; ++k) {
    const float* critic = params + network.critic_offset(k);
    network.critic().forward(critic, inputs, ws);
    network.critic().backward_squared(critic, inputs, ones, ws, fisher.data() + network.critic_offset(k));
  }
}

}  // namespace

Eigen::VectorXf diagonal_fisher(const SacNetwork<float>& network, const Eigen::VectorXf& parameters,
                                const TransitionBatch& sample, Rng& rng, bool include_critic) {
  const Eigen::Index n = sample.observations.cols();
  Eigen::VectorXf fisher = Eigen::VectorXf::Zero(parameters.size());
  if (n == 0) return fisher;
  MlpWorkspace<float> ws(network.actor().shape(), n);
  const SacGaussian g = sac_gaussian(network, parameters.data(), sample.observations, ws);
  // For u = μ + σε: ∂ log N(u; μ, σ)/∂μ = ε/σ and ∂/∂log σ = ε² − 1; tanh's Jacobian term does
  // not depend on θ once u is drawn.
  const int actions = network.action_size();
  Eigen::MatrixXf d_out(2 * actions, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int d = 0; d < actions; ++d) {
      const auto eps = static_cast<float>(rng.normal());
      d_out(d, i) = eps * std::exp(-g.log_std(d, i));
      d_out(actions + d, i) = g.inside(d, i) * (eps * eps - 1.0F);
    }
  }
  network.actor().backward_squared(parameters.data(), sample.observations, d_out, ws, fisher.data());
  if (include_critic) add_sac_critic_importance(network, parameters.data(), sample, fisher);
  fisher /= static_cast<float>(n);
  return fisher;
}

Eigen::VectorXf analytic_fisher(const SacNetwork<float>& network, const Eigen::VectorXf& parameters,
                                const TransitionBatch& sample, bool include_critic) {
  const Eigen::Index n = sample.observations.cols();
  Eigen::VectorXf fisher = Eigen::VectorXf::Zero(parameters.size());
  if (n == 0) return fisher;
  const float* params = parameters.data();
  MlpWorkspace<float> ws(network.actor().shape(), n);
  const SacGaussian g = sac_gaussian(network, params, sample.observations, ws);
  // One backward per output row (the forward's activations stay in the workspace): the
  // Gaussian's Fisher in (μ_d, log σ_d) is diag(1/σ_d², 2), so the cross terms vanish.
  const int actions = network.action_size();
  Eigen::VectorXf log_std_part = Eigen::VectorXf::Zero(network.actor_count());
  Eigen::MatrixXf d_out(2 * actions, n);
  for (int d = 0; d < actions; ++d) {
    d_out.setZero();
    d_out.row(d) = (-g.log_std.row(d)).array().exp().matrix();
    network.actor().backward_squared(params, sample.observations, d_out, ws, fisher.data());
    d_out.setZero();
    d_out.row(actions + d) = g.inside.row(d);
    network.actor().backward_squared(params, sample.observations, d_out, ws, log_std_part.data());
  }
  fisher.head(network.actor_count()) += 2.0F * log_std_part;
  if (include_critic) add_sac_critic_importance(network, params, sample, fisher);
  fisher /= static_cast<float>(n);
  return fisher;
}

Ewc::Ewc(double lambda, const EwcConfig& config, TaskSample sample)
    : lambda_(lambda),
      config_(config),
      mode_(parse_fisher_mode(config.fisher)),
      analytic_(config.estimate == "analytic"),
      sample_(std::move(sample)) {
  if (!analytic_ && config.estimate != "monte_carlo") {
    throw InputError("ewc.estimate: '" + config.estimate + "' is not monte_carlo or analytic");
  }
}

void Ewc::start_task(const TaskStart& /*task*/) { sample_.start_segment(); }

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
  for (auto& v : sample_.state("ewc")) state.push_back(std::move(v));
  return state;
}

void Ewc::restore(const std::vector<NamedVector>& state) {
  std::vector<EwcAnchor> anchors;
  std::size_t i = 0;
  for (; i < state.size() && state[i].name == kEwcFisherName; i += 2) {
    if (i + 1 >= state.size() || state[i + 1].name != kEwcAnchorName ||
        state[i].values.size() != state[i + 1].values.size()) {
      throw InputError("checkpoint: EWC state is not pairs of Fisher and anchor");
    }
    anchors.push_back({state[i].values, state[i + 1].values});
  }
  anchors_ = std::move(anchors);
  sample_.restore({state.begin() + static_cast<std::ptrdiff_t>(i), state.end()}, "ewc");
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

Eigen::VectorXf Ewc::task_fisher(const ActorCritic<float>& network, const TaskEnd& task) const {
  const Eigen::MatrixXf states = sample_.columns(task.final_rollout_states);
  return analytic_ ? analytic_fisher(network, task.parameters, states, config_.regularize_critic)
                   : diagonal_fisher(network, task.parameters, states, task.rng, config_.regularize_critic);
}

Eigen::VectorXf Ewc::task_fisher(const SacNetwork<float>& network, const TaskEnd& task) const {
  if (task.replay == nullptr) throw RunError("EWC on SAC: the task ended without a replay buffer");
  const TransitionBatch sample = replay_sample(*task.replay, sample_.capacity(), task.rng);
  return analytic_ ? analytic_fisher(network, task.parameters, sample, config_.regularize_critic)
                   : diagonal_fisher(network, task.parameters, sample, task.rng, config_.regularize_critic);
}

void Ewc::end_task(const TaskEnd& task) {
  consolidate(visit_network(task.network, [&](const auto& network) { return task_fisher(network, task); }),
              task.parameters);
  sample_.clear();
}

}  // namespace otec
