#pragma once
// EWC (Kirkpatrick et al.; paper Eq. 11–12): after each task, the diagonal Fisher of the
// policy F_i = mean over the task's sample of states (core/cl/task_sample.hpp; the paper's is the
// final rollout; SAC's is drawn from its replay buffer) of (∂ log π(a|s)/∂θ_i)², a ~ π(·|s), from per-sample squared
// gradients, or its expectation over a in closed form (`ewc.estimate: analytic`); while training later tasks the loss
// gains λ·Σ_i F_i (θ_i − θ*_i)² (no ½), whose gradient 2λ·F∘(θ − θ*) joins PPO's before clipping.
#include <Eigen/Dense>
#include <vector>

#include "core/cl/ewc_config.hpp"
#include "core/cl/task_sample.hpp"
#include "core/rl/method_hooks.hpp"
#include "core/rl/sac_network.hpp"

namespace otec {

enum class FisherMode { sum, replace, online, separate };
FisherMode parse_fisher_mode(const std::string& name);

// The empirical diagonal Fisher over the whole parameter vector (zeros where a parameter
// is not regularized): the mean net and log σ from log π, the critic (if asked) from V.
Eigen::VectorXf diagonal_fisher(const ActorCritic<float>& network, const Eigen::VectorXf& parameters,
                                const Eigen::MatrixXf& states, Rng& rng, bool include_critic);

// The same Fisher in closed form: for the diagonal Gaussian π = N(μ(s), σ²) (tanh-squashed or not:
// the Fisher is invariant under the squashing bijection) E_a[(∂ log π/∂θ)²] is, per state,
// Σ_d (∂μ_d/∂θ_i)²/σ_d² for the mean net and 2 for each log σ_d; no draw, no noise.
Eigen::VectorXf analytic_fisher(const ActorCritic<float>& network, const Eigen::VectorXf& parameters,
                                const Eigen::MatrixXf& states, bool include_critic);

// SAC's: per transition (s, a) of `sample`, log π's squared gradient with ã ~ π(·|s) for the actor
// (μ and log σ are both the actor's outputs), (∂Q_k(s, a)/∂φ_k)² for each critic if asked.
Eigen::VectorXf diagonal_fisher(const SacNetwork<float>& network, const Eigen::VectorXf& parameters,
                                const TransitionBatch& sample, Rng& rng, bool include_critic);

// SAC's in closed form, as Continual World's EWC: per state Σ_d (∂μ_d/∂θ_i)²/σ_d² + 2(∂log σ_d/∂θ_i)²
// (log σ depends on the state here), nothing where log σ's clip holds.
Eigen::VectorXf analytic_fisher(const SacNetwork<float>& network, const Eigen::VectorXf& parameters,
                                const TransitionBatch& sample, bool include_critic);

// The names of EWC's state vectors (checkpoints keep them as the matrices `fisher` and `anchor`).
inline constexpr const char* kEwcFisherName = "ewc_fisher";
inline constexpr const char* kEwcAnchorName = "ewc_anchor";

struct EwcAnchor {
  Eigen::VectorXf fisher;
  Eigen::VectorXf parameters;  // θ*
};

class Ewc final : public MethodHooks {
 public:
  Ewc(double lambda, const EwcConfig& config, TaskSample sample = {});

  double penalty(const Eigen::Ref<const Eigen::VectorXf>& parameters) const override;
  void add_gradient(const Eigen::Ref<const Eigen::VectorXf>& parameters, Eigen::Ref<Eigen::VectorXf> gradient) override;
  void start_task(const TaskStart& task) override;
  void after_update(const UpdateSeen& update) override {
    if (update.rollout != nullptr) sample_.offer(update.rollout->observations);
  }
  void end_task(const TaskEnd& task) override;

  // Combines one task's Fisher with what came before, as the mode says.
  void consolidate(const Eigen::VectorXf& task_fisher, const Eigen::VectorXf& parameters);
  const std::vector<EwcAnchor>& anchors() const { return anchors_; }
  // Every anchor as the pair ("ewc_fisher", F), ("ewc_anchor", θ*), in anchor order, then the
  // task sample of the segment under way.
  std::vector<NamedVector> state() const override;
  void restore(const std::vector<NamedVector>& state) override;
  double lambda() const { return lambda_; }
  void set_strength(double lambda) override { lambda_ = lambda; }

 private:
  double lambda_;
  EwcConfig config_;
  FisherMode mode_;
  bool analytic_;
  Eigen::VectorXf task_fisher(const ActorCritic<float>& network, const TaskEnd& task) const;
  Eigen::VectorXf task_fisher(const SacNetwork<float>& network, const TaskEnd& task) const;

  TaskSample sample_;
  std::vector<EwcAnchor> anchors_;  // one, except in separate mode (one per task)
};

}  // namespace otec
