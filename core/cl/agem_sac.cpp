#include "core/cl/agem_sac.hpp"

#include "core/cl/agem.hpp"
#include "core/cl/task_sample.hpp"
#include "core/common/errors.hpp"
#include "core/rl/sac_network.hpp"

namespace otec {

SacAgem::SacAgem(const AgemConfig& config, Eigen::Index batch_size, std::uint64_t seed)
    : config_(config), batch_(batch_size), memory_(seed) {}

void SacAgem::start_task(const TaskStart& task) {
  resume(task);
  memory_.start_task();
}

void SacAgem::resume(const TaskStart& task) {
  if (task.transition_loss == nullptr) throw RunError("A-GEM on SAC: the learner has no loss on transitions");
  loss_ = task.transition_loss;
  if (reference_.size() == 0) {
    const auto* network = task.network.sac_network();
    if (network == nullptr) throw RunError("A-GEM on SAC: the learner is not SAC");
    const int obs = network->observation_size(), act = network->action_size();
    transitions_ = TransitionBatch(obs, act, batch_);
    minibatch_ = Eigen::MatrixXf::Zero(2 * obs + act + 2, batch_);
    reference_ = Eigen::VectorXf::Zero(task.parameters.size());
  }
}

void SacAgem::add_gradient(const Eigen::Ref<const Eigen::VectorXf>& parameters, Eigen::Ref<Eigen::VectorXf> gradient) {
  if (memory_.empty()) return;
  memory_.draw(batch_, minibatch_);
  const Eigen::Index obs = transitions_.observations.rows(), act = transitions_.actions.rows();
  transitions_.observations = minibatch_.topRows(obs);
  transitions_.actions = minibatch_.middleRows(obs, act);
  transitions_.rewards = minibatch_.row(obs + act).transpose();
  transitions_.next_observations = minibatch_.middleRows(obs + act + 1, obs);
  transitions_.terminals = minibatch_.row(2 * obs + act + 1).transpose();
  loss_->gradient(parameters.data(), transitions_, reference_);
  agem_project(gradient, reference_);
}

void SacAgem::end_task(const TaskEnd& task) {
  if (task.replay == nullptr) throw RunError("A-GEM on SAC: the task ended without a replay buffer");
  const TransitionBatch kept = replay_sample(*task.replay, config_.memory_per_task, task.rng);
  Eigen::MatrixXf columns(2 * kept.observations.rows() + kept.actions.rows() + 2, kept.observations.cols());
  columns << kept.observations, kept.actions, kept.rewards.transpose(), kept.next_observations,
      kept.terminals.transpose();
  memory_.append(columns, config_.memory_per_task);
}

}  // namespace otec
