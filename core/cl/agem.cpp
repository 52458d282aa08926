#include "core/cl/agem.hpp"

#include "core/common/errors.hpp"

namespace otec {

void agem_project(Eigen::Ref<Eigen::VectorXf> gradient, const Eigen::Ref<const Eigen::VectorXf>& reference) {
  const double dot = gradient.cast<double>().dot(reference.cast<double>());
  const double norm2 = reference.cast<double>().squaredNorm();
  if (dot >= 0.0 || norm2 == 0.0) return;
  gradient -= static_cast<float>(dot / norm2) * reference;
}

Agem::Agem(const AgemConfig& config, const PpoConfig& ppo, std::uint64_t seed)
    // The actor's PPO loss: the clipped surrogate and the entropy term, no value loss.
    : config_(config),
      coefficients_{ppo.clip_range, 0.0, ppo.ent_coef, true, false},
      batch_(ppo.batch_size),
      memory_(seed) {}

void Agem::start_task(const TaskStart& task) {
  resume(task);
  memory_.start_task();
}

void Agem::resume(const TaskStart& task) {
  if (!loss_) {
    observations_ = task.network.actor().shape().inputs();
    loss_.emplace(task.network, batch_);
    minibatch_ = Eigen::MatrixXf::Zero(observations_ + kActionSize + 2, batch_);
    reference_ = Eigen::VectorXf::Zero(task.parameters.size());
    zero_returns_ = Eigen::VectorXf::Zero(batch_);
    log_probs_ = Eigen::VectorXf::Zero(batch_);
    advantages_ = Eigen::VectorXf::Zero(batch_);
  }
}

void Agem::add_gradient(const Eigen::Ref<const Eigen::VectorXf>& parameters, Eigen::Ref<Eigen::VectorXf> gradient) {
  if (memory_.empty()) return;
  memory_.draw(batch_, minibatch_);
  const Eigen::Index a = observations_, lp = observations_ + kActionSize;
  log_probs_ = minibatch_.row(lp).transpose();
  advantages_ = minibatch_.row(lp + 1).transpose();
  const PpoMinibatch<float> batch{minibatch_.topRows(a), minibatch_.middleRows(a, kActionSize), log_probs_, advantages_,
                                  zero_returns_};
  reference_.setZero();
  loss_->evaluate(parameters.data(), batch, coefficients_, reference_.data());
  agem_project(gradient, reference_);
}

void Agem::end_task(const TaskEnd& task) {
  if (task.final_rollout == nullptr) throw RunError("A-GEM needs the task's final rollout");
  const RolloutBuffer& r = *task.final_rollout;
  Eigen::MatrixXf samples(r.observations.rows() + kActionSize + 2, r.size());
  samples << r.observations, r.actions, r.log_probs.transpose(), r.advantages.transpose();
  memory_.append(samples, config_.memory_per_task);
}

std::vector<NamedVector> Agem::state() const { return memory_.state("agem"); }

void Agem::restore(const std::vector<NamedVector>& state) { memory_.restore(state, "agem"); }

}  // namespace otec
