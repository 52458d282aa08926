#include "core/cl/behaviour_cloning.hpp"

namespace otec {
namespace {

// Per remembered sample, beside the state: μ* and log σ*.
constexpr Eigen::Index kTargets = 2 * Eigen::Index{kActionSize};

}  // namespace

BehaviourCloning::BehaviourCloning(double lambda, const BcConfig& config, std::uint64_t seed, Eigen::Index batch_size)
    : lambda_(lambda), config_(config), batch_(batch_size), memory_(seed) {}

void BehaviourCloning::start_task(const TaskStart& task) {
  resume(task);
  memory_.start_task();
}

void BehaviourCloning::resume(const TaskStart& task) {
  if (network_ == nullptr) {
    network_ = &task.network;
    workspace_.emplace(task.network.actor().shape(), batch_);
    minibatch_ = Eigen::MatrixXf::Zero(task.network.actor().shape().inputs() + kTargets, batch_);
    d_mean_ = Eigen::MatrixXf::Zero(kActionSize, batch_);
  }
}

double behaviour_cloning_loss(const ActorCritic<float>& network, const float* parameters,
                              const Eigen::Ref<const Eigen::MatrixXf>& samples, double lambda, MlpWorkspace<float>& ws,
                              Eigen::MatrixXf& d_mean, float* gradient) {
  const Eigen::Index n = samples.cols();
  const Eigen::Index obs = samples.rows() - kTargets;
  const auto states = samples.topRows(obs);
  const auto targets = samples.middleRows(obs, kActionSize);
  const auto target_log_std = samples.bottomRows(kActionSize);
  const auto mean = network.actor().forward(parameters, states, ws);
  const Eigen::Index ls = network.log_std_offset();
  const Eigen::Map<const Eigen::VectorXf> log_std(parameters + ls, kActionSize);
  const double loss = ((mean - targets).cast<double>().squaredNorm() +
                       (target_log_std.colwise() - log_std).cast<double>().squaredNorm()) *
                      lambda / static_cast<double>(n);
  if (gradient != nullptr) {
    const auto scale = static_cast<float>(2.0 * lambda / static_cast<double>(n));
    d_mean.leftCols(n) = scale * (mean - targets);
    network.actor().backward(parameters, states, d_mean.leftCols(n), ws, gradient);
    for (Eigen::Index d = 0; d < kActionSize; ++d) {
      gradient[ls + d] += scale * (static_cast<float>(n) * log_std[d] - target_log_std.row(d).sum());
    }
  }
  return loss;
}

double BehaviourCloning::penalty(const Eigen::Ref<const Eigen::VectorXf>& parameters) const {
  if (memory_.empty() || network_ == nullptr) return 0.0;
  MlpWorkspace<float> ws(network_->actor().shape(), memory_.size());
  Eigen::MatrixXf d_mean(kActionSize, memory_.size());
  return behaviour_cloning_loss(*network_, parameters.data(), memory_.data(), lambda_, ws, d_mean, nullptr);
}

void BehaviourCloning::add_gradient(const Eigen::Ref<const Eigen::VectorXf>& parameters,
                                    Eigen::Ref<Eigen::VectorXf> gradient) {
  // λ = 0 (or nothing remembered yet) adds nothing and draws nothing: PPO bit for bit.
  if (lambda_ == 0.0 || memory_.empty()) return;
  memory_.draw(batch_, minibatch_);
  behaviour_cloning_loss(*network_, parameters.data(), minibatch_, lambda_, *workspace_, d_mean_, gradient.data());
}

void BehaviourCloning::end_task(const TaskEnd& task) {
  const Eigen::MatrixXf& states = task.final_rollout_states;
  const Eigen::Index observations = states.rows();
  MlpWorkspace<float> ws(task.network.actor().shape(), states.cols());
  Eigen::MatrixXf samples(observations + kTargets, states.cols());
  samples.topRows(observations) = states;
  samples.middleRows(observations, kActionSize) = task.network.actor().forward(task.parameters.data(), states, ws);
  samples.bottomRows(kActionSize).colwise() = task.parameters.segment(task.network.log_std_offset(), kActionSize);
  memory_.append(samples, config_.memory_per_task);
}

std::vector<NamedVector> BehaviourCloning::state() const { return memory_.state("bc"); }

void BehaviourCloning::restore(const std::vector<NamedVector>& state) { memory_.restore(state, "bc"); }

}  // namespace otec
