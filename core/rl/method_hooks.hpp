#pragma once
// A continual-learning method's hooks into a learner's update: a penalty on the parameters and
// its gradient term (or another reshaping of the update's gradient, as A-GEM's projection),
// parameters written back after each optimizer step (PackNet's frozen weights), calls at the
// start and end of each task and after each update, and, for methods that integrate along the
// training path (SI), each optimizer step. PPO's and SAC's updates call only this interface, so
// they do not know which method runs; it lives here, with the learners that call it, and the
// methods of core/cl/ implement it (core/rl/ includes nothing of core/cl/). docs/architecture.md
// lists when each hook is called.
#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/common/rng.hpp"
#include "core/rl/actor_critic.hpp"
#include "core/rl/policy_view.hpp"
#include "core/rl/replay_buffer.hpp"
#include "core/rl/rollout_buffer.hpp"

namespace otec {

// The learner's own loss on transitions a method remembers: SAC's gradient of L_Q + L_π (the
// flat layout) at `parameters`, its current targets and α, ã and ã′ drawn from its own noise
// stream. What A-GEM's reference gradient is on SAC, as Continual World's AGEM_SAC.
class TransitionLoss {
 public:
  virtual void gradient(const float* parameters, const TransitionBatch& batch, Eigen::VectorXf& out) = 0;

 protected:
  TransitionLoss() = default;
  TransitionLoss(const TransitionLoss&) = default;
  TransitionLoss& operator=(const TransitionLoss&) = default;
  ~TransitionLoss() = default;
};

// What a method may look at when a task starts.
struct TaskStart {
  const PolicyView& network;                  // the learner's networks (PPO's ActorCritic, SAC's SacNetwork)
  const Eigen::VectorXf& parameters;          // what the task's training starts from
  std::size_t task = 0;                       // its position in the training order
  std::size_t tasks = 1;                      // the training order's length
  TransitionLoss* transition_loss = nullptr;  // SAC's loss on remembered transitions (PPO: none)
};

// What a method may look at when a task ends.
struct TaskEnd {
  const PolicyView& network;
  const Eigen::VectorXf& parameters;
  const Eigen::MatrixXf& final_rollout_states;   // observations × n_steps of PPO's last rollout (SAC: none)
  Rng& rng;                                      // for a ~ π(·|s) in the Fisher, and draws from `replay`
  const RolloutBuffer* final_rollout = nullptr;  // PPO's whole last rollout, advantages included
  const ReplayBuffer* replay = nullptr;          // SAC's replay buffer, which its methods sample the task from
};

// What a method may look at after each update: its env steps (a PPO rollout, a SAC block) and
// PPO's rollout (null on SAC).
struct UpdateSeen {
  long env_steps = 0;
  const RolloutBuffer* rollout = nullptr;
};

// One entry of a method's state, for checkpoints: a float vector (importance, anchor, running
// sums, memories) or, for counts (rows, tasks, draws, env steps), integers, exact at any size.
struct NamedVector {
  NamedVector() = default;
  NamedVector(std::string entry, Eigen::VectorXf floats) : name(std::move(entry)), values(std::move(floats)) {}
  static NamedVector of_counts(std::string entry, std::vector<std::int64_t> integers) {
    NamedVector v;
    v.name = std::move(entry);
    v.counts = std::move(integers);
    return v;
  }
  std::string name;
  Eigen::VectorXf values;
  std::vector<std::int64_t> counts;  // a count entry's integers (its `values` then empty)
};

class MethodHooks {
 public:
  virtual ~MethodHooks() = default;
  virtual double penalty(const Eigen::Ref<const Eigen::VectorXf>& parameters) const = 0;
  // Adds the method's term to a minibatch's gradient, which holds PPO's own gradient already
  // (so a method may also reshape it, as A-GEM's projection does).
  virtual void add_gradient(const Eigen::Ref<const Eigen::VectorXf>& parameters,
                            Eigen::Ref<Eigen::VectorXf> gradient) = 0;
  // Before each task's training.
  virtual void start_task(const TaskStart& /*task*/) {}
  // A run resumed from a checkpoint between two consolidations (restore() done): continue the
  // current segment from `task.parameters` without starting a new one.
  virtual void resume(const TaskStart& /*task*/) {}
  // After each update (the methods that sample the whole task take PPO's rollout's columns here).
  virtual void after_update(const UpdateSeen& /*update*/) {}
  // After every optimizer step, after each rollout and at each task's end before end_task: a
  // method that holds parameters fixed (PackNet) writes them back here.
  virtual void constrain(Eigen::VectorXf& /*parameters*/) {}
  // A task-aware method evaluates each task with parameters of its own (PackNet: the task's
  // mask); `slot` is the position in the training order that last trained the task.
  virtual bool task_aware() const { return false; }
  virtual Eigen::VectorXf task_parameters(std::size_t /*slot*/, const Eigen::VectorXf& parameters) const {
    return parameters;
  }
  // Whether after_step wants every optimizer step (PPO then keeps the minibatch's own gradient).
  virtual bool observes_steps() const { return false; }
  // After each optimizer step: the minibatch's PPO gradient (before the method's term and the
  // clip) and the parameters after the step.
  virtual void after_step(const Eigen::VectorXf& /*task_gradient*/, const Eigen::VectorXf& /*parameters*/) {}
  virtual void end_task(const TaskEnd& task) = 0;
  // The strength λ from here on (`lambda_schedule: shift` rescales it after each consolidation);
  // a method without a strength ignores it.
  virtual void set_strength(double /*lambda*/) {}
  // The state a checkpoint keeps and a resumed run restores (EWC's is stored on its own).
  virtual std::vector<NamedVector> state() const { return {}; }
  virtual void restore(const std::vector<NamedVector>& /*state*/) {}
};

}  // namespace otec
