#pragma once
// Behaviour-cloning replay (as in ClonEx, policy distillation): at each task's end the actor's
// outputs on `memory_per_task` states of the task (a uniform sample of all its rollouts, or of
// its final rollout: cl.task_sample) are kept; while later tasks train, every PPO minibatch is
// joined by a memory minibatch of the same size and the loss gains
//   mse: λ · mean_b (‖μ_θ(s_b) − μ*_b‖² + ‖log σ − log σ*_b‖²), or
//   kl:  λ · mean_b KL(π*_b ‖ π_θ) = λ · mean_b Σ_d [log σ_d − log σ*_bd + (σ*_bd² + (μ*_bd − μ_d)²)/(2σ_d²) − ½],
// μ*, log σ* the outputs when s_b's task ended: one extra forward and backward of the actor.
// On SAC (ClonEx-SAC's cloning of the actor) the states are drawn from the replay buffer at the
// task's end, log σ is the actor's output at each state, and each SAC minibatch is joined by one.
#include <Eigen/Dense>
#include <cstdint>
#include <optional>
#include <string>

#include "core/cl/replay_memory.hpp"
#include "core/cl/task_sample.hpp"
#include "core/common/config_schema.hpp"
#include "core/rl/method_hooks.hpp"
#include "core/rl/sac_network.hpp"

namespace otec {

// `bc`: behaviour-cloning replay, λ·mean over a memory minibatch of a distance between the policy
// and the one each state's task ended with.
struct BcConfig {
  double lambda = 0.01;       // strength λ
  int memory_per_task = 256;  // states kept of each task (cl.task_sample), with the actor's outputs then
  std::string loss = "mse";  // mse: ‖μ − μ*‖² + ‖log σ − log σ*‖² | kl: KL(π* ‖ π) of the Gaussians (ClonEx's)
};

inline void describe(ConfigVisitor& v, BcConfig& c) {
  v.field({"lambda", &c.lambda, "strength λ of ppo_bc when experiment.lambda is empty"});
  v.field({"memory_per_task", &c.memory_per_task,
           "states kept of each task as cl.task_sample says, with the actor's μ and log σ then (final_rollout: at "
           "most ppo.n_steps)"});
  v.field({"loss",
           &c.loss,
           "the distance to the remembered policy: mse (‖μ − μ*‖² + ‖log σ − log σ*‖²) or kl (KL(π* ‖ π) of the "
           "Gaussians, as ClonEx)",
           false,
           {"mse", "kl"}});
}

enum class CloningLoss { mse, kl };

// The loss above over the columns of `samples` (the state, then μ*, then log σ*), with its
// gradient added to `gradient` when that is not null. `ws` and `d_output` (the actor's outputs ×
// at least samples.cols()) are the caller's buffers.
double behaviour_cloning_loss(const ActorCritic<float>& network, const float* parameters,
                              const Eigen::Ref<const Eigen::MatrixXf>& samples, double lambda, CloningLoss loss,
                              MlpWorkspace<float>& ws, Eigen::MatrixXf& d_output, float* gradient);
double behaviour_cloning_loss(const SacNetwork<float>& network, const float* parameters,
                              const Eigen::Ref<const Eigen::MatrixXf>& samples, double lambda, CloningLoss loss,
                              MlpWorkspace<float>& ws, Eigen::MatrixXf& d_output, float* gradient);

class BehaviourCloning final : public MethodHooks {
 public:
  BehaviourCloning(double lambda, const BcConfig& config, std::uint64_t seed, Eigen::Index batch_size,
                   TaskSampleMode sampling = TaskSampleMode::final_rollout);

  // Over the whole memory (for tests; training uses minibatches).
  double penalty(const Eigen::Ref<const Eigen::VectorXf>& parameters) const override;
  void add_gradient(const Eigen::Ref<const Eigen::VectorXf>& parameters, Eigen::Ref<Eigen::VectorXf> gradient) override;
  void start_task(const TaskStart& task) override;
  void resume(const TaskStart& task) override;
  void after_update(const UpdateSeen& update) override {
    if (update.rollout != nullptr) sample_.offer(update.rollout->observations);
  }
  void end_task(const TaskEnd& task) override;
  std::vector<NamedVector> state() const override;
  void restore(const std::vector<NamedVector>& state) override;
  void set_strength(double lambda) override { lambda_ = lambda; }

  // The memory: per sample the state, then μ* and log σ* (observations + 2·actions rows);
  // checkpoints keep it as bc_memory and bc_layout.
  const ReplayMemory& memory() const { return memory_; }

 private:
  double lambda_;
  BcConfig config_;
  CloningLoss loss_;
  Eigen::Index batch_;
  TaskSample sample_;
  // The columns the memory keeps of a task: states, then the actor's outputs at them.
  Eigen::MatrixXf task_memory(const ActorCritic<float>& network, const TaskEnd& task) const;
  Eigen::MatrixXf task_memory(const SacNetwork<float>& network, const TaskEnd& task) const;
  double loss(const float* parameters, const Eigen::Ref<const Eigen::MatrixXf>& samples, MlpWorkspace<float>& ws,
              Eigen::MatrixXf& d_output, float* gradient) const;

  const PolicyView* network_ = nullptr;
  ReplayMemory memory_;
  std::optional<MlpWorkspace<float>> workspace_;
  Eigen::MatrixXf minibatch_, d_output_;
};

}  // namespace otec
