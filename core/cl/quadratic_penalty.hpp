#pragma once
// What L2, L2-init, MAS and SI share (docs/methods.md): the penalty λ·Σ_i Ω_i (θ_i − θ*_i)² (no ½)
// over the regularized parameters, whose gradient 2λ·Ω∘(θ − θ*) joins PPO's before the
// clip. The methods differ only in how they set the importance Ω and the anchor θ*.
#include <Eigen/Dense>
#include <vector>

#include "core/rl/method_hooks.hpp"

namespace otec {

// How many leading parameters a method regularizes: the policy (mean net and log σ), or the
// whole vector with the critic.
Eigen::Index regularized_count(const PolicyView& network, bool regularize_critic);

class QuadraticPenalty : public MethodHooks {
 public:
  explicit QuadraticPenalty(double lambda) : lambda_(lambda) {}

  double penalty(const Eigen::Ref<const Eigen::VectorXf>& parameters) const override;
  void add_gradient(const Eigen::Ref<const Eigen::VectorXf>& parameters, Eigen::Ref<Eigen::VectorXf> gradient) override;
  std::vector<NamedVector> state() const override;
  void restore(const std::vector<NamedVector>& state) override;

  double lambda() const { return lambda_; }
  void set_strength(double lambda) override { lambda_ = lambda; }
  const Eigen::VectorXf& importance() const { return importance_; }  // Ω (empty before the first anchor)
  const Eigen::VectorXf& anchor() const { return anchor_; }          // θ*

 protected:
  enum class Combine { add, replace };
  // Ω ← Ω + task_importance (add) or task_importance (replace), zero past the regularized
  // parameters; θ* ← parameters.
  void consolidate(const Eigen::Ref<const Eigen::VectorXf>& task_importance, const Eigen::VectorXf& parameters,
                   Combine combine);
  // The method's own vectors beyond Ω and θ*, for state()/restore().
  virtual std::vector<NamedVector> extra_state() const { return {}; }
  virtual void restore_extra(const std::vector<NamedVector>& /*state*/) {}

 private:
  double lambda_;
  Eigen::VectorXf importance_, anchor_;
};

// The vector or the counts called `name` in `state`; throw InputError naming it when it is missing.
const Eigen::VectorXf& state_vector(const std::vector<NamedVector>& state, const std::string& name);
const std::vector<std::int64_t>& state_counts(const std::vector<NamedVector>& state, const std::string& name);

}  // namespace otec
