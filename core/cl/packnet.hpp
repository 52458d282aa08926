#pragma once
// PackNet (Mallya & Lazebnik 2018), as Continual World runs it: the actor's weights are shared
// out among the tasks. Task t trains the weights no earlier task kept; at the rollout where
// `retrain_fraction` of its env steps remain it keeps, layer by layer, the largest 1/(T − t) of
// them by magnitude (T tasks in the training order; the last keeps all that are left; per layer,
// as the paper prunes, since the output layer's weights are far smaller), sets the others to zero
// and retrains the kept ones alone; at its end they are frozen. The actor's biases train on the
// first task only, as in the paper; log σ and the critic are not masked (deterministic
// evaluation does not read them). Frozen weights are written back after every optimizer step,
// so they stay bit-identical, and their gradients are zeroed before the clip. The one
// task-aware method: task t is evaluated with the weights of tasks ≤ t only (the plant knows its
// site), so R[last][t] = R[t][t] and nothing is forgotten, at the price of capacity.
#include <Eigen/Dense>
#include <vector>

#include "core/common/config_schema.hpp"
#include "core/rl/method_hooks.hpp"

namespace otec {

// `packnet`: PackNet (Mallya & Lazebnik 2018): per task a share of the free actor weights, pruned by
// magnitude, retrained, then frozen; each task evaluated with its own mask.
struct PackNetConfig {
  double retrain_fraction = 0.1;  // share of each task's env steps (whole rollouts) that retrain the kept weights
};

inline void describe(ConfigVisitor& v, PackNetConfig& c) {
  v.field({"retrain_fraction", &c.retrain_fraction,
           "share of each task's env steps, at its end, that retrain the kept weights after pruning (whole rollouts; "
           "Continual World's 0.1), in [0, 1)"});
}

class PackNet final : public MethodHooks {
 public:
  // `steps_per_task`: the env steps each task trains (whole rollouts).
  PackNet(const PackNetConfig& config, long steps_per_task);

  double penalty(const Eigen::Ref<const Eigen::VectorXf>& /*parameters*/) const override { return 0.0; }
  void add_gradient(const Eigen::Ref<const Eigen::VectorXf>& parameters, Eigen::Ref<Eigen::VectorXf> gradient) override;
  void start_task(const TaskStart& task) override;
  void resume(const TaskStart& task) override;
  void after_update(const UpdateSeen& update) override;
  void constrain(Eigen::VectorXf& parameters) override;
  void end_task(const TaskEnd& task) override;
  bool task_aware() const override { return true; }
  Eigen::VectorXf task_parameters(std::size_t slot, const Eigen::VectorXf& parameters) const override;
  // packnet_owner (per parameter: 0 free, s + 1 kept by task s) and the counts packnet_layout =
  // [tasks done, the task's env steps so far, pruned yet (0 or 1)].
  std::vector<NamedVector> state() const override;
  void restore(const std::vector<NamedVector>& state) override;

  const Eigen::VectorXf& owner() const { return owner_; }

 private:
  void layout(const PolicyView& network, Eigen::Index size);
  // Which entries are held, and at what, for the phase that starts now.
  void hold(const Eigen::Ref<const Eigen::VectorXf>& parameters);
  void prune(Eigen::VectorXf& parameters);

  PackNetConfig config_;
  long prune_at_;                               // env steps into a task after which it prunes
  std::vector<Eigen::Index> weights_, biases_;  // the actor's weight and bias entries
  std::vector<std::size_t> layer_ends_;         // weights_[layer_ends_[l - 1], layer_ends_[l]) is layer l
  Eigen::VectorXf owner_;
  std::vector<Eigen::Index> held_;  // entries written back after every step
  Eigen::VectorXf held_values_;     // their values (in held_'s order)
  int slot_ = 0;                    // tasks done
  std::size_t slots_ = 1;           // tasks in the training order
  long steps_ = 0;                  // env steps into the current task
  bool pruned_ = false, prune_pending_ = false;
};

}  // namespace otec
