#pragma once
// MAS (Aljundi et al. 2018): the importance of a parameter is how much the policy's output
// moves with it, Ω_i = mean over the task's sample of states (core/cl/task_sample.hpp) of |∂(‖μ(s)‖² + ‖log σ‖²)/∂θ_i|
// (for the critic, with regularize_critic, of V(s)²; on SAC, as Continual World's MAS, of
// ‖μ(s)‖² + ‖log σ(s)‖² and Q_k(s, a)² on transitions drawn from the replay buffer), summed over tasks; the penalty is
// λ·Σ Ω_i (θ_i − θ*_i)² toward the parameters after the latest task.
#include <Eigen/Dense>

#include "core/cl/quadratic_penalty.hpp"
#include "core/cl/task_sample.hpp"
#include "core/common/config_schema.hpp"
#include "core/rl/sac_network.hpp"

namespace otec {

// `mas`: Memory Aware Synapses, Ω = mean over states of |∂(‖μ(s)‖² + ‖log σ‖²)/∂θ|, summed over tasks.
struct MasConfig {
  double lambda = 1.0;             // strength λ
  bool regularize_critic = false;  // also anchor the critic, importance |∂V²/∂φ|
};

inline void describe(ConfigVisitor& v, MasConfig& c) {
  v.field({"lambda", &c.lambda, "strength λ of ppo_mas when experiment.lambda is empty"});
  v.field({"regularize_critic", &c.regularize_critic, "also anchor the critic, with importance |∂V²/∂φ|"});
}

// One task's Ω over the whole parameter vector (zeros past the regularized parameters): per
// layer one GEMM on |Δ| and |A|.
Eigen::VectorXf mas_importance(const ActorCritic<float>& network, const Eigen::VectorXf& parameters,
                               const Eigen::MatrixXf& states, bool include_critic);

// SAC's, on transitions (s, a) of its replay buffer.
Eigen::VectorXf mas_importance(const SacNetwork<float>& network, const Eigen::VectorXf& parameters,
                               const TransitionBatch& sample, bool include_critic);

class Mas final : public QuadraticPenalty {
 public:
  Mas(double lambda, const MasConfig& config, TaskSample sample = {})
      : QuadraticPenalty(lambda), config_(config), sample_(std::move(sample)) {}
  void start_task(const TaskStart& /*task*/) override { sample_.start_segment(); }
  void after_update(const UpdateSeen& update) override {
    if (update.rollout != nullptr) sample_.offer(update.rollout->observations);
  }
  void end_task(const TaskEnd& task) override;

 private:
  std::vector<NamedVector> extra_state() const override { return sample_.state("mas"); }
  void restore_extra(const std::vector<NamedVector>& state) override { sample_.restore(state, "mas"); }

  Eigen::VectorXf task_importance(const ActorCritic<float>& network, const TaskEnd& task) const;
  Eigen::VectorXf task_importance(const SacNetwork<float>& network, const TaskEnd& task) const;

  MasConfig config_;
  TaskSample sample_;
};

}  // namespace otec
