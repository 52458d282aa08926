#pragma once
// What a continual-learning method adds to PPO: a penalty on the parameters, its gradient
// (added to the PPO gradient before clipping), and an update at the end of each task.
// PPO's update calls only this interface, so it does not know which method runs.
#include <Eigen/Dense>

#include "core/common/rng.hpp"
#include "core/rl/actor_critic.hpp"

namespace otec {

// What a method may look at when a task ends.
struct TaskEnd {
  const ActorCritic<float>& network;
  const Eigen::VectorXf& parameters;
  const Eigen::MatrixXf& final_rollout_states;  // observations × n_steps of the task's last rollout
  Rng& rng;                                     // for a ~ π(·|s) in the Fisher
};

class Regularizer {
 public:
  virtual ~Regularizer() = default;
  virtual double penalty(const Eigen::Ref<const Eigen::VectorXf>& parameters) const = 0;
  virtual void add_gradient(const Eigen::Ref<const Eigen::VectorXf>& parameters,
                            Eigen::Ref<Eigen::VectorXf> gradient) const = 0;
  virtual void end_task(const TaskEnd& task) = 0;
};

}  // namespace otec
