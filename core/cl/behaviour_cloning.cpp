#include "core/cl/behaviour_cloning.hpp"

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
    network_ = &ppo_network(task.network, "behaviour cloning");
    workspace_.emplace(network_->actor().shape(), batch_);
    // Per remembered sample, beside the state: μ* and log σ*.
    minibatch_ =
        Eigen::MatrixXf::Zero(network_->actor().shape().inputs() + 2 * Eigen::Index{network_->action_size()}, batch_);
    d_mean_ = Eigen::MatrixXf::Zero(network_->action_size(), batch_);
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

double BehaviourCloning::penalty(const Eigen::Ref<const Eigen::VectorXf>& parameters) const {
  if (memory_.empty() || network_ == nullptr) return 0.0;
  MlpWorkspace<float> ws(network_->actor().shape(), memory_.size());
  Eigen::MatrixXf d_mean(network_->action_size(), memory_.size());
  return behaviour_cloning_loss(*network_, parameters.data(), memory_.data(), lambda_, loss_, ws, d_mean, nullptr);
}

void BehaviourCloning::add_gradient(const Eigen::Ref<const Eigen::VectorXf>& parameters,
                                    Eigen::Ref<Eigen::VectorXf> gradient) {
  // λ = 0 (or nothing remembered yet) adds nothing and draws nothing: PPO bit for bit.
  if (lambda_ == 0.0 || memory_.empty()) return;
  memory_.draw(batch_, minibatch_);
  behaviour_cloning_loss(*network_, parameters.data(), minibatch_, lambda_, loss_, *workspace_, d_mean_,
                         gradient.data());
}

void BehaviourCloning::end_task(const TaskEnd& task) {
  const Eigen::MatrixXf states = sample_.columns(task.final_rollout_states);
  const Eigen::Index observations = states.rows();
  const ActorCritic<float>& network = ppo_network(task.network, "behaviour cloning");
  MlpWorkspace<float> ws(network.actor().shape(), states.cols());
  const Eigen::Index actions = network.action_size();
  Eigen::MatrixXf samples(observations + 2 * actions, states.cols());
  samples.topRows(observations) = states;
  samples.middleRows(observations, actions) = network.actor().forward(task.parameters.data(), states, ws);
  samples.bottomRows(actions).colwise() = task.parameters.segment(network.log_std_offset(), actions);
  memory_.append(samples, config_.memory_per_task);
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
