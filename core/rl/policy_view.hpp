#pragma once
// What a continual-learning method may know of the learner's networks, whichever learner it
// hooks into: how long the flat parameter vector is and how many of its leading parameters
// are the policy's (what a method regularizes unless told to take the critics too). PPO's
// ActorCritic and SAC's SacNetwork are both one. The methods that reach into the policy's
// outputs (EWC's Fisher, MAS, BC, A-GEM, PackNet's masks) still need PPO's network, which
// actor_critic() gives; on another learner it is null.
#include <Eigen/Dense>

namespace otec {

template <typename Scalar>
class ActorCritic;

class PolicyView {
 public:
  virtual ~PolicyView() = default;
  virtual Eigen::Index parameter_count() const = 0;
  virtual Eigen::Index policy_count() const = 0;
  virtual const ActorCritic<float>* actor_critic() const { return nullptr; }

 protected:
  PolicyView() = default;
  PolicyView(const PolicyView&) = default;
  PolicyView& operator=(const PolicyView&) = default;
};

// PPO's network behind `policy`; throws RunError naming `method` on another learner (the method
// table pairs such a method with PPO alone).
const ActorCritic<float>& ppo_network(const PolicyView& policy, const char* method);

}  // namespace otec
