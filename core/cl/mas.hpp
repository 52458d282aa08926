#pragma once
// MAS (Aljundi et al. 2018): the importance of a parameter is how much the policy's output
// moves with it, Ω_i = mean over the task's sample of states (core/cl/task_sample.hpp) of |∂(‖μ(s)‖² + ‖log σ‖²)/∂θ_i|
// (for the critic, with regularize_critic, of V(s)²), summed over tasks; the penalty is
// λ·Σ Ω_i (θ_i − θ*_i)² toward the parameters after the latest task.
#include <Eigen/Dense>

#include "core/cl/method_configs.hpp"
#include "core/cl/quadratic_penalty.hpp"
#include "core/cl/task_sample.hpp"

namespace otec {

// One task's Ω over the whole parameter vector (zeros past the regularized parameters): per
// layer one GEMM on |Δ| and |A|.
Eigen::VectorXf mas_importance(const ActorCritic<float>& network, const Eigen::VectorXf& parameters,
                               const Eigen::MatrixXf& states, bool include_critic);

class Mas final : public QuadraticPenalty {
 public:
  Mas(double lambda, const MasConfig& config, TaskSample sample = {})
      : QuadraticPenalty(lambda), config_(config), sample_(std::move(sample)) {}
  void start_task(const TaskStart& /*task*/) override { sample_.start_segment(); }
  void observe_rollout(const RolloutBuffer& rollout) override { sample_.offer(rollout.observations); }
  void end_task(const TaskEnd& task) override;

 private:
  std::vector<NamedVector> extra_state() const override { return sample_.state("mas"); }
  void restore_extra(const std::vector<NamedVector>& state) override { sample_.restore(state, "mas"); }

  MasConfig config_;
  TaskSample sample_;
};

}  // namespace otec
