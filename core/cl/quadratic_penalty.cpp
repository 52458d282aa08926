#include "core/cl/quadratic_penalty.hpp"

#include "core/common/errors.hpp"

namespace otec {

Eigen::Index regularized_count(const PolicyView& network, bool regularize_critic) {
  return regularize_critic ? network.parameter_count() : network.policy_count();
}

double QuadraticPenalty::penalty(const Eigen::Ref<const Eigen::VectorXf>& parameters) const {
  if (anchor_.size() == 0) return 0.0;
  return lambda_ * (importance_.array() * (parameters - anchor_).array().square()).cast<double>().sum();
}

void QuadraticPenalty::add_gradient(const Eigen::Ref<const Eigen::VectorXf>& parameters,
                                    Eigen::Ref<Eigen::VectorXf> gradient) {
  // λ = 0 (or no anchor yet) adds nothing at all, so the run is PPO's bit for bit.
  if (lambda_ == 0.0 || anchor_.size() == 0) return;
  gradient.array() += static_cast<float>(2.0 * lambda_) * importance_.array() * (parameters - anchor_).array();
}

void QuadraticPenalty::consolidate(const Eigen::Ref<const Eigen::VectorXf>& task_importance,
                                   const Eigen::VectorXf& parameters, Combine combine) {
  if (importance_.size() == 0 || combine == Combine::replace) importance_ = Eigen::VectorXf::Zero(parameters.size());
  importance_.head(task_importance.size()) += task_importance;
  anchor_ = parameters;
}

std::vector<NamedVector> QuadraticPenalty::state() const {
  std::vector<NamedVector> out;
  if (anchor_.size() > 0) out = {{"importance", importance_}, {"anchor", anchor_}};
  for (auto& extra : extra_state()) out.push_back(std::move(extra));
  return out;
}

void QuadraticPenalty::restore(const std::vector<NamedVector>& state) {
  importance_.resize(0);
  anchor_.resize(0);
  for (const auto& v : state) {
    if (v.name == "importance") importance_ = v.values;
    if (v.name == "anchor") anchor_ = v.values;
  }
  if (importance_.size() != anchor_.size()) throw InputError("checkpoint: importance and anchor differ in length");
  restore_extra(state);
}

const Eigen::VectorXf& state_vector(const std::vector<NamedVector>& state, const std::string& name) {
  for (const auto& v : state) {
    if (v.name == name) return v.values;
  }
  throw InputError("checkpoint: the method's state has no '" + name + "' vector");
}

const std::vector<std::int64_t>& state_counts(const std::vector<NamedVector>& state, const std::string& name) {
  for (const auto& v : state) {
    if (v.name == name) return v.counts;
  }
  throw InputError("checkpoint: the method's state has no '" + name + "' counts");
}

}  // namespace otec
