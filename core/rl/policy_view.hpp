#pragma once
// What a continual-learning method may know of the learner's networks, whichever learner it
// hooks into: how long the flat parameter vector is and how many of its leading parameters
// are the policy's (what a method regularizes unless told to take the critics too). PPO's
// ActorCritic and SAC's SacNetwork are both one. A method that reaches into the policy's
// outputs (EWC's Fisher, MAS, BC, A-GEM, PackNet's masks) writes one overload per network and
// calls it through visit_network, so a learner without its overload does not compile.
#include <Eigen/Dense>
#include <stdexcept>

namespace otec {

template <typename Scalar>
class ActorCritic;
template <typename Scalar>
class SacNetwork;

class PolicyView {
 public:
  virtual ~PolicyView() = default;
  virtual Eigen::Index parameter_count() const = 0;
  virtual Eigen::Index policy_count() const = 0;
  virtual const ActorCritic<float>* actor_critic() const { return nullptr; }
  virtual const SacNetwork<float>* sac_network() const { return nullptr; }

 protected:
  PolicyView() = default;
  PolicyView(const PolicyView&) = default;
  PolicyView& operator=(const PolicyView&) = default;
};

// `f` called with the concrete network behind `view` (PPO's ActorCritic or SAC's SacNetwork);
// the caller includes both networks' headers.
template <typename F>
decltype(auto) visit_network(const PolicyView& view, F&& f) {
  if (const auto* ppo = view.actor_critic()) return f(*ppo);
  if (const auto* sac = view.sac_network()) return f(*sac);
  throw std::logic_error("a policy view of no learner's network");
}

// PPO's network behind `policy`; throws RunError naming `method` on another learner (the method
// table pairs such a method with PPO alone).
const ActorCritic<float>& ppo_network(const PolicyView& policy, const char* method);

}  // namespace otec
