#pragma once
// SI (Zenke et al. 2017): each parameter's contribution to the drop of the task's loss along
// the training path, ω_i = −Σ_steps g_i·Δθ_i (g the minibatch's PPO gradient, before the
// penalty and the clip; Δθ the optimizer's step), turned at the task's end into
// Ω_i += relu(ω_i / ((θ_i,end − θ_i,start)² + ξ)), ω ← 0; the penalty is λ·Σ Ω_i (θ_i − θ*_i)².
#include <Eigen/Dense>

#include "core/cl/quadratic_penalty.hpp"
#include "core/common/config_schema.hpp"

namespace otec {

// `si`: Synaptic Intelligence, Ω += relu(ω / ((θ_end − θ_start)² + ξ)) with ω the path integral −Σ g·Δθ.
struct SiConfig {
  double lambda = 100.0;           // strength λ
  double damping = 0.1;            // ξ
  bool regularize_critic = false;  // also anchor the critic
};

inline void describe(ConfigVisitor& v, SiConfig& c) {
  v.field({"lambda", &c.lambda, "strength λ of ppo_si when experiment.lambda is empty"});
  v.field({"damping", &c.damping, "ξ in Ω += relu(ω / ((θ_end − θ_start)² + ξ)), positive"});
  v.field({"regularize_critic", &c.regularize_critic, "also anchor the critic"});
}

class Si final : public QuadraticPenalty {
 public:
  Si(double lambda, const SiConfig& config) : QuadraticPenalty(lambda), config_(config) {}
  void start_task(const TaskStart& task) override;
  // The path integral continues from the parameters the checkpoint held.
  void resume(const TaskStart& task) override { previous_ = task.parameters; }
  bool observes_steps() const override { return true; }
  void after_step(const Eigen::VectorXf& task_gradient, const Eigen::VectorXf& parameters) override;
  void end_task(const TaskEnd& task) override;

  const Eigen::VectorXf& path_integral() const { return omega_; }  // ω of the task so far

 private:
  std::vector<NamedVector> extra_state() const override;
  void restore_extra(const std::vector<NamedVector>& state) override;

  SiConfig config_;
  Eigen::VectorXf omega_;     // ω, over the whole parameter vector
  Eigen::VectorXf start_;     // θ at the task's start
  Eigen::VectorXf previous_;  // θ before the current step
};

}  // namespace otec
