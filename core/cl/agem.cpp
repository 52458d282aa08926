#include "core/cl/agem.hpp"

#include <cmath>
#include <limits>

#include "core/common/errors.hpp"
#include "core/rl/gaussian.hpp"

namespace otec {

void agem_project(Eigen::Ref<Eigen::VectorXf> gradient, const Eigen::Ref<const Eigen::VectorXf>& reference) {
  const double dot = gradient.cast<double>().dot(reference.cast<double>());
  const double norm2 = reference.cast<double>().squaredNorm();
  if (dot >= 0.0 || norm2 == 0.0) return;
  const double scale = dot / norm2;
  if (std::fabs(scale) <= std::numeric_limits<float>::max()) {
    gradient -= static_cast<float>(scale) * reference;
    return;
  }
  // A reference of float's subnormal size (|g_ref| ≈ 1e-41, its policy's ratio clipped almost
  // everywhere) makes the scale overflow a float, though the projection g − (g·r/|r|²) r is no
  // larger than g: so it is taken in double.
  gradient = (gradient.cast<double>() - scale * reference.cast<double>()).cast<float>();
}

Agem::Agem(const AgemConfig& config, const PpoConfig& ppo, std::uint64_t seed, TaskSampleMode sampling)
    // The actor's PPO loss: the clipped surrogate and the entropy term, no value loss.
    : config_(config),
      coefficients_{ppo.clip_range, 0.0, ppo.ent_coef, true, false, kAgemMaxLogRatio},
      batch_(ppo.batch_size),
      memory_(seed),
      sample_(sampling, config.memory_per_task, seed) {}

void Agem::start_task(const TaskStart& task) {
  resume(task);
  memory_.start_task();
  sample_.start_segment();
}

namespace {

// A rollout's transitions as memory columns: the state, the action, log π_old and the advantage.
Eigen::MatrixXf transitions(const RolloutBuffer& r) {
  Eigen::MatrixXf columns(r.observations.rows() + r.actions.rows() + 2, r.size());
  columns << r.observations, r.actions, r.log_probs.transpose(), r.advantages.transpose();
  return columns;
}

}  // namespace

void Agem::after_update(const UpdateSeen& update) {
  if (update.rollout != nullptr && sample_.mode() == TaskSampleMode::reservoir)
    sample_.offer(transitions(*update.rollout));
}

void Agem::resume(const TaskStart& task) {
  if (!loss_) {
    const ActorCritic<float>& network = ppo_network(task.network, "A-GEM");
    observations_ = network.actor().shape().inputs();
    actions_ = network.action_size();
    loss_.emplace(network, batch_);
    minibatch_ = Eigen::MatrixXf::Zero(observations_ + actions_ + 2, batch_);
    reference_ = Eigen::VectorXf::Zero(task.parameters.size());
    zero_returns_ = Eigen::VectorXf::Zero(batch_);
    log_probs_ = Eigen::VectorXf::Zero(batch_);
    advantages_ = Eigen::VectorXf::Zero(batch_);
  }
}

void Agem::add_gradient(const Eigen::Ref<const Eigen::VectorXf>& parameters, Eigen::Ref<Eigen::VectorXf> gradient) {
  if (memory_.empty()) return;
  memory_.draw(batch_, minibatch_);
  const Eigen::Index a = observations_, lp = observations_ + actions_;
  log_probs_ = minibatch_.row(lp).transpose();
  advantages_ = minibatch_.row(lp + 1).transpose();
  const PpoMinibatch<float> batch{minibatch_.topRows(a), minibatch_.middleRows(a, actions_), log_probs_, advantages_,
                                  zero_returns_};
  reference_.setZero();
  loss_->evaluate(parameters.data(), batch, coefficients_, reference_.data());
  agem_project(gradient, reference_);
}

void Agem::end_task(const TaskEnd& task) {
  if (task.final_rollout == nullptr) throw RunError("A-GEM needs the task's final rollout");
  Eigen::MatrixXf kept = sample_.columns(transitions(*task.final_rollout));
  if (sample_.mode() == TaskSampleMode::reservoir) {
    // The sample spans the task's rollouts, each collected by the policy of its time: their
    // log π_old would make the reference loss's ratio π_θ/π_old measure the distance to those
    // earlier policies. The reference is the policy the task ended with, so its log π.
    const ActorCritic<float>& network = ppo_network(task.network, "A-GEM");
    const Eigen::Index obs = network.actor().shape().inputs();
    const int actions = network.action_size();
    MlpWorkspace<float> ws(network.actor().shape(), kept.cols());
    const Eigen::MatrixXf mean = network.actor().forward(task.parameters.data(), kept.topRows(obs), ws);
    const float* log_std = task.parameters.data() + network.log_std_offset();
    const bool squashed = network.squashed();
    for (Eigen::Index c = 0; c < kept.cols(); ++c) {
      const float* action = kept.col(c).data() + obs;
      kept(obs + actions, c) = squashed ? squashed_gaussian_log_prob(action, mean.col(c).data(), log_std, actions)
                                        : gaussian_log_prob(action, mean.col(c).data(), log_std, actions);
    }
  }
  memory_.append(kept, config_.memory_per_task);
  sample_.clear();
}

std::vector<NamedVector> Agem::state() const {
  std::vector<NamedVector> state = memory_.state("agem");
  for (auto& v : sample_.state("agem")) state.push_back(std::move(v));
  return state;
}

void Agem::restore(const std::vector<NamedVector>& state) {
  memory_.restore(state, "agem");
  sample_.restore(state, "agem");
}

}  // namespace otec
