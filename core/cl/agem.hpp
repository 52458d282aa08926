#pragma once
// A-GEM (Chaudhry et al. 2019) for PPO: each task's end keeps `memory_per_task` transitions
// (s, a, log π_old, advantage) of the task (a uniform sample of all its rollouts, log π_old then
// that of the policy the task ended with; or of its final rollout: cl.task_sample); every PPO minibatch then draws a
// memory minibatch of the same size, g_ref = ∇ of the actor's PPO loss on it, and when the PPO gradient g would raise
// that loss (g·g_ref < 0) it is projected:
//   g ← g − (g·g_ref / ‖g_ref‖²) g_ref,
// before the method-free clip and Adam step. A-GEM has no strength λ.
#include <Eigen/Dense>
#include <cstdint>
#include <optional>

#include "core/cl/replay_memory.hpp"
#include "core/cl/task_sample.hpp"
#include "core/common/config_schema.hpp"
#include "core/rl/method_hooks.hpp"
#include "core/rl/ppo_config.hpp"
#include "core/rl/ppo_loss.hpp"

namespace otec {

// `agem`: A-GEM, the PPO gradient projected so it does not raise the actor's loss on a memory minibatch.
struct AgemConfig {
  int memory_per_task = 256;  // transitions kept of each task (cl.task_sample)
};

inline void describe(ConfigVisitor& v, AgemConfig& c) {
  v.field({"memory_per_task", &c.memory_per_task,
           "transitions (s, a, log π, advantage) kept of each task as cl.task_sample says (final_rollout: at most "
           "ppo.n_steps)"});
}

// The cap on log π − log π_old in the reference loss: transitions of earlier tasks under a
// policy that has moved since can have ratios beyond a float's range (e^88).
inline constexpr double kAgemMaxLogRatio = 20.0;

// The projection itself: g unchanged when g·g_ref ≥ 0, else its component against g_ref removed.
void agem_project(Eigen::Ref<Eigen::VectorXf> gradient, const Eigen::Ref<const Eigen::VectorXf>& reference);

class Agem final : public MethodHooks {
 public:
  Agem(const AgemConfig& config, const PpoConfig& ppo, std::uint64_t seed,
       TaskSampleMode sampling = TaskSampleMode::final_rollout);

  double penalty(const Eigen::Ref<const Eigen::VectorXf>& /*parameters*/) const override { return 0.0; }
  void add_gradient(const Eigen::Ref<const Eigen::VectorXf>& parameters, Eigen::Ref<Eigen::VectorXf> gradient) override;
  void start_task(const TaskStart& task) override;
  void resume(const TaskStart& task) override;
  void after_update(const UpdateSeen& update) override;
  void end_task(const TaskEnd& task) override;
  std::vector<NamedVector> state() const override;
  void restore(const std::vector<NamedVector>& state) override;

  // The reference gradient of the last minibatch (for tests).
  const Eigen::VectorXf& reference_gradient() const { return reference_; }
  // Per transition: the state, the action, log π_old and the advantage; checkpoints keep it as
  // agem_memory and agem_layout.
  const ReplayMemory& memory() const { return memory_; }

 private:
  AgemConfig config_;
  PpoCoefficients coefficients_;
  Eigen::Index batch_;
  ReplayMemory memory_;
  TaskSample sample_;
  Eigen::Index observations_ = 0;
  Eigen::Index actions_ = 0;  // the network's action_size()
  std::optional<PpoLoss<float>> loss_;
  Eigen::MatrixXf minibatch_;
  Eigen::VectorXf log_probs_, advantages_;  // the minibatch's, contiguous for PpoLoss
  Eigen::VectorXf reference_, zero_returns_;
};

}  // namespace otec
