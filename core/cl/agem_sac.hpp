#pragma once
// A-GEM on SAC, as Continual World's AGEM_SAC: each task's end keeps `memory_per_task`
// transitions (s, a, r, s′, terminal) drawn from the replay buffer; every SAC gradient step then
// draws a memory minibatch of sac.batch_size, g_ref = ∇(L_Q + L_π) on it (SAC's own losses, at
// the current targets and α: TransitionLoss), and when the step's gradient g over the actor and
// both critics would raise that loss (g·g_ref < 0) it is projected as on PPO (agem.hpp). α's
// gradient is left alone. A-GEM has no strength λ.
#include <Eigen/Dense>
#include <cstdint>

#include "core/cl/agem.hpp"
#include "core/cl/replay_memory.hpp"
#include "core/rl/method_hooks.hpp"

namespace otec {

class SacAgem final : public MethodHooks {
 public:
  SacAgem(const AgemConfig& config, Eigen::Index batch_size, std::uint64_t seed);

  double penalty(const Eigen::Ref<const Eigen::VectorXf>& /*parameters*/) const override { return 0.0; }
  void add_gradient(const Eigen::Ref<const Eigen::VectorXf>& parameters, Eigen::Ref<Eigen::VectorXf> gradient) override;
  void start_task(const TaskStart& task) override;
  void resume(const TaskStart& task) override;
  void end_task(const TaskEnd& task) override;
  std::vector<NamedVector> state() const override { return memory_.state("agem"); }
  void restore(const std::vector<NamedVector>& state) override { memory_.restore(state, "agem"); }

  const Eigen::VectorXf& reference_gradient() const { return reference_; }  // the last step's (for tests)
  // Per transition: s, a, r, s′, terminal; checkpoints keep it as agem_memory and agem_layout.
  const ReplayMemory& memory() const { return memory_; }

 private:
  AgemConfig config_;
  Eigen::Index batch_;
  ReplayMemory memory_;
  TransitionLoss* loss_ = nullptr;
  Eigen::MatrixXf minibatch_;
  TransitionBatch transitions_{1, 1, 0};  // the minibatch as the loss takes it
  Eigen::VectorXf reference_;
};

}  // namespace otec
