#include "core/cl/si.hpp"

namespace otec {

void Si::start_task(const TaskStart& task) {
  start_ = task.parameters;
  previous_ = task.parameters;
  if (omega_.size() != task.parameters.size()) omega_ = Eigen::VectorXf::Zero(task.parameters.size());
}

void Si::after_step(const Eigen::VectorXf& task_gradient, const Eigen::VectorXf& parameters) {
  omega_.array() -= task_gradient.array() * (parameters - previous_).array();
  previous_ = parameters;
}

void Si::end_task(const TaskEnd& task) {
  const Eigen::Index count = regularized_count(task.network, config_.regularize_critic);
  const auto damping = static_cast<float>(config_.damping);
  const Eigen::VectorXf moved = (task.parameters - start_).head(count);
  const Eigen::VectorXf omega =
      (omega_.head(count).array() / (moved.array().square() + damping)).cwiseMax(0.0F).matrix();
  consolidate(omega, task.parameters, Combine::add);
  omega_.setZero();
}

std::vector<NamedVector> Si::extra_state() const {
  if (omega_.size() == 0) return {};
  return {{"si_omega", omega_}, {"si_start", start_}};
}

void Si::restore_extra(const std::vector<NamedVector>& state) {
  for (const auto& v : state) {
    if (v.name == "si_omega") omega_ = v.values;
    if (v.name == "si_start") start_ = v.values;
  }
  previous_ = start_;
}

}  // namespace otec
