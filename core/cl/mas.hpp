#pragma once
// MAS (Aljundi et al. 2018): the importance of a parameter is how much the policy's output
// moves with it, Ω_i = mean over the final rollout's states of |∂(‖μ(s)‖² + ‖log σ‖²)/∂θ_i|
// (for the critic, with regularize_critic, of V(s)²), summed over tasks; the penalty is
// λ·Σ Ω_i (θ_i − θ*_i)² toward the parameters after the latest task.
#include <Eigen/Dense>

#include "core/cl/method_configs.hpp"
#include "core/cl/quadratic_penalty.hpp"

namespace otec {

// One task's Ω over the whole parameter vector (zeros past the regularized parameters): per
// layer one GEMM on |Δ| and |A|.
Eigen::VectorXf mas_importance(const ActorCritic<float>& network, const Eigen::VectorXf& parameters,
                               const Eigen::MatrixXf& states, bool include_critic);

class Mas final : public QuadraticPenalty {
 public:
  Mas(double lambda, const MasConfig& config) : QuadraticPenalty(lambda), config_(config) {}
  void end_task(const TaskEnd& task) override;

 private:
  MasConfig config_;
};

}  // namespace otec
