#pragma once
// What a continual-learning method adds to PPO: a penalty on the parameters, its gradient
// (added to the PPO gradient before clipping), hooks at the start and end of each task, and,
// for methods that integrate along the training path (SI), each optimizer step.
// PPO's update calls only this interface, so it does not know which method runs; it lives
// here, with the PPO that calls it, and the methods of core/cl/ implement it (core/rl/
// includes nothing of core/cl/).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "core/common/rng.hpp"
#include "core/rl/actor_critic.hpp"
#include "core/rl/policy_view.hpp"
#include "core/rl/rollout_buffer.hpp"

namespace otec {

// What a method may look at when a task starts.
struct TaskStart {
  const PolicyView& network;          // the learner's networks (PPO's ActorCritic, SAC's SacNetwork)
  const Eigen::VectorXf& parameters;  // what the task's training starts from
  std::size_t task = 0;               // its position in the training order
  std::size_t tasks = 1;              // the training order's length
};

// What a method may look at when a task ends.
struct TaskEnd {
  const PolicyView& network;
  const Eigen::VectorXf& parameters;
  const Eigen::MatrixXf& final_rollout_states;   // observations × n_steps of PPO's last rollout (SAC: none)
  Rng& rng;                                      // for a ~ π(·|s) in the Fisher
  const RolloutBuffer* final_rollout = nullptr;  // PPO's whole last rollout, advantages included
};

// One vector of a method's state (importance, anchor, running sums, memories), for checkpoints.
struct NamedVector {
  std::string name;
  Eigen::VectorXf values;
};

class Regularizer {
 public:
  virtual ~Regularizer() = default;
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
  // After each rollout's update, with its observations, actions, log-probabilities and
  // advantages (the methods that sample the whole task take their columns here).
  virtual void observe_rollout(const RolloutBuffer& /*rollout*/) {}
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
