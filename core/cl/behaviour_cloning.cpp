#include "core/cl/behaviour_cloning.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/errors.hpp"

namespace otec {
BehaviourCloning::BehaviourCloning(double lambda, const BcConfig& config, std::uint64_t seed, Eigen::Index batch_size,
                                   TaskSampleMode sampling)
    : lambda_(lambda),
      config_(config),
      loss_(config.loss == "kl" ? CloningLoss::kl : CloningLoss::mse),
      batch_(batch_size),
      sample_(sampling, config.memory_per_task, seed),
      memory_(seed) {
  if (config.loss != "kl" && config.loss != "mse") throw InputError("bc.loss: '" + config.loss + "' is not mse or kl");
}

void BehaviourCloning::start_task(const TaskStart& task) {
  resume(task);
  memory_.start_task();
  sample_.start_segment();
}

void BehaviourCloning::resume(const TaskStart& task) {
  if (network_ == nullptr) {
    network_ = &task.network;
    visit_network(task.network, [this](const auto& network) {
      workspace_.emplace(network.actor().shape(), batch_);
      // Per remembered sample, beside the state: μ* and log σ*.
      minibatch_ =
          Eigen::MatrixXf::Zero(network.actor().shape().inputs() + 2 * Eigen::Index{network.action_size()}, batch_);
      d_output_ = Eigen::MatrixXf::Zero(network.actor().shape().outputs(), batch_);
    });
  }
}

namespace {

// λ·mean_b KL(N(μ*_b, σ*_b²) ‖ N(μ_b, σ²)) summed over the action dimensions, and its gradient:
// ∂/∂μ_bd = (λ/n)(μ_bd − μ*_bd)/σ_d², ∂/∂log σ_d = (λ/n)Σ_b [1 − (σ*_bd² + (μ*_bd − μ_bd)²)/σ_d²].
double kl_loss(const ActorCritic<float>& network, const float* parameters,
               const Eigen::Ref<const Eigen::MatrixXf>& states, const Eigen::Ref<const Eigen::MatrixXf>& targets,
               const Eigen::Ref<const Eigen::MatrixXf>& target_log_std, double lambda, MlpWorkspace<float>& ws,
               Eigen::MatrixXf& d_mean, float* gradient) {
  const Eigen::Index n = states.cols();
  const auto mean = network.actor().forward(parameters, states, ws);
  const Eigen::Index ls = network.log_std_offset();
  const double scale = lambda / static_cast<double>(n);
  double total = 0.0;
  const Eigen::Index actions = network.action_size();
  Eigen::ArrayXd d_log_std = Eigen::ArrayXd::Zero(actions);
  for (Eigen::Index d = 0; d < actions; ++d) {
    const double log_sigma = parameters[ls + d];
    const double inverse_variance = std::exp(-2.0 * log_sigma);
    for (Eigen::Index b = 0; b < n; ++b) {
      const double gap = static_cast<double>(mean(d, b)) - targets(d, b);
      const double spread = std::exp(2.0 * static_cast<double>(target_log_std(d, b))) + gap * gap;
      total += log_sigma - target_log_std(d, b) + 0.5 * spread * inverse_variance - 0.5;
      if (gradient != nullptr) {
        d_mean(d, b) = static_cast<float>(scale * gap * inverse_variance);
        d_log_std[d] += 1.0 - spread * inverse_variance;
      }
    }
  }
  if (gradient != nullptr) {
    network.actor().backward(parameters, states, d_mean.leftCols(n), ws, gradient);
    for (Eigen::Index d = 0; d < actions; ++d) gradient[ls + d] += static_cast<float>(scale * d_log_std[d]);
  }
  return scale * total;
}

}  // namespace

double behaviour_cloning_loss(const ActorCritic<float>& network, const float* parameters,
                              const Eigen::Ref<const Eigen::MatrixXf>& samples, double lambda, CloningLoss loss_kind,
                              MlpWorkspace<float>& ws, Eigen::MatrixXf& d_mean, float* gradient) {
  const Eigen::Index n = samples.cols();
  const Eigen::Index actions = network.action_size();
  const Eigen::Index obs = samples.rows() - 2 * actions;
  const auto states = samples.topRows(obs);
  const auto targets = samples.middleRows(obs, actions);
  const auto target_log_std = samples.bottomRows(actions);
  if (loss_kind == CloningLoss::kl) {
    return kl_loss(network, parameters, states, targets, target_log_std, lambda, ws, d_mean, gradient);
  }
  const auto mean = network.actor().forward(parameters, states, ws);
  const Eigen::Index ls = network.log_std_offset();
  const Eigen::Map<const Eigen::VectorXf> log_std(parameters + ls, actions);
  const double loss = ((mean - targets).cast<double>().squaredNorm() +
                       (target_log_std.colwise() - log_std).cast<double>().squaredNorm()) *
                      lambda / static_cast<double>(n);
  if (gradient != nullptr) {
    const auto scale = static_cast<float>(2.0 * lambda / static_cast<double>(n));
    d_mean.leftCols(n) = scale * (mean - targets);
    network.actor().backward(parameters, states, d_mean.leftCols(n), ws, gradient);
    for (Eigen::Index d = 0; d < actions; ++d) {
      gradient[ls + d] += scale * (static_cast<float>(n) * log_std[d] - target_log_std.row(d).sum());
    }
  }
  return loss;
}

double behaviour_cloning_loss(const SacNetwork<float>& network, const float* parameters,
                              const Eigen::Ref<const Eigen::MatrixXf>& samples, double lambda, CloningLoss loss_kind,
                              MlpWorkspace<float>& ws, Eigen::MatrixXf& d_output, float* gradient) {
  const Eigen::Index n = samples.cols();
  const Eigen::Index actions = network.action_size();
  const Eigen::Index obs = samples.rows() - 2 * actions;
  const auto states = samples.topRows(obs);
  const SacGaussian g = sac_gaussian(network, parameters, states, ws);
  const double scale = lambda / static_cast<double>(n);
  double total = 0.0;
  for (Eigen::Index b = 0; b < n; ++b) {
    for (Eigen::Index d = 0; d < actions; ++d) {
      const double gap = static_cast<double>(g.mean(d, b)) - samples(obs + d, b);
      const double log_sigma = g.log_std(d, b), target_log_sigma = samples(obs + actions + d, b);
      double d_mu = 0.0, d_log_sigma = 0.0;
      if (loss_kind == CloningLoss::kl) {
        // KL(N(μ*, σ*²) ‖ N(μ, σ²)) with σ the actor's at the state.
        const double inverse_variance = std::exp(-2.0 * log_sigma);
        const double spread = std::exp(2.0 * target_log_sigma) + gap * gap;
        total += log_sigma - target_log_sigma + 0.5 * spread * inverse_variance - 0.5;
        d_mu = scale * gap * inverse_variance;
        d_log_sigma = scale * (1.0 - spread * inverse_variance);
      } else {
        total += gap * gap + (log_sigma - target_log_sigma) * (log_sigma - target_log_sigma);
        d_mu = 2.0 * scale * gap;
        d_log_sigma = 2.0 * scale * (log_sigma - target_log_sigma);
      }
      d_output(d, b) = static_cast<float>(d_mu);
      d_output(actions + d, b) = g.inside(d, b) * static_cast<float>(d_log_sigma);
    }
  }
  if (gradient != nullptr) network.actor().backward(parameters, states, d_output.leftCols(n), ws, gradient);
  return scale * total;
}

double BehaviourCloning::loss(const float* parameters, const Eigen::Ref<const Eigen::MatrixXf>& samples,
                              MlpWorkspace<float>& ws, Eigen::MatrixXf& d_output, float* gradient) const {
  return visit_network(*network_, [&](const auto& network) {
    return behaviour_cloning_loss(network, parameters, samples, lambda_, loss_, ws, d_output, gradient);
  });
}

double BehaviourCloning::penalty(const Eigen::Ref<const Eigen::VectorXf>& parameters) const {
  if (memory_.empty() || network_ == nullptr) return 0.0;
  return visit_network(*network_, [&](const auto& network) {
    MlpWorkspace<float> ws(network.actor().shape(), memory_.size());
    Eigen::MatrixXf d_output(network.actor().shape().outputs(), memory_.size());
    return behaviour_cloning_loss(network, parameters.data(), memory_.data(), lambda_, loss_, ws, d_output, nullptr);
  });
}

void BehaviourCloning::add_gradient(const Eigen::Ref<const Eigen::VectorXf>& parameters,
                                    Eigen::Ref<Eigen::VectorXf> gradient) {
  // λ = 0 (or nothing remembered yet) adds nothing and draws nothing: PPO bit for bit.
  if (lambda_ == 0.0 || memory_.empty()) return;
  memory_.draw(batch_, minibatch_);
  loss(parameters.data(), minibatch_, *workspace_, d_output_, gradient.data());
}

Eigen::MatrixXf BehaviourCloning::task_memory(const ActorCritic<float>& network, const TaskEnd& task) const {
  const Eigen::MatrixXf states = sample_.columns(task.final_rollout_states);
  const Eigen::Index observations = states.rows();
  MlpWorkspace<float> ws(network.actor().shape(), states.cols());
  const Eigen::Index actions = network.action_size();
  Eigen::MatrixXf samples(observations + 2 * actions, states.cols());
  samples.topRows(observations) = states;
  samples.middleRows(observations, actions) = network.actor().forward(task.parameters.data(), states, ws);
  samples.bottomRows(actions).colwise() = task.parameters.segment(network.log_std_offset(), actions);
  return samples;
}

Eigen::MatrixXf BehaviourCloning::task_memory(const SacNetwork<float>& network, const TaskEnd& task) const {
  if (task.replay == nullptr) throw RunError("behaviour cloning on SAC: the task ended without a replay buffer");
  const TransitionBatch drawn = replay_sample(*task.replay, config_.memory_per_task, task.rng);
  const Eigen::Index observations = drawn.observations.rows(), n = drawn.observations.cols();
  MlpWorkspace<float> ws(network.actor().shape(), std::max<Eigen::Index>(n, 1));
  const SacGaussian g = sac_gaussian(network, task.parameters.data(), drawn.observations, ws);
  Eigen::MatrixXf samples(observations + 2 * Eigen::Index{network.action_size()}, n);
  samples << drawn.observations, g.mean, g.log_std;
  return samples;
}

void BehaviourCloning::end_task(const TaskEnd& task) {
  memory_.append(visit_network(task.network, [&](const auto& network) { return task_memory(network, task); }),
                 config_.memory_per_task);
  sample_.clear();
}

std::vector<NamedVector> BehaviourCloning::state() const {
  std::vector<NamedVector> state = memory_.state("bc");
  for (auto& v : sample_.state("bc")) state.push_back(std::move(v));
  return state;
}

void BehaviourCloning::restore(const std::vector<NamedVector>& state) {
  memory_.restore(state, "bc");
  sample_.restore(state, "bc");
}

}  // namespace otec
