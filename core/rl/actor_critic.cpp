#include "core/rl/actor_critic.hpp"

#include <cmath>
#include <string>
#include <type_traits>

#include "core/common/errors.hpp"

namespace otec {

template <typename Scalar>
ActorCritic<Scalar>::ActorCritic(int observation_size, const NetworkConfig& config, int action_size)
    : actor_(MlpShape(observation_size, config.hidden, action_size, parse_activation(config.activation))),
      critic_(MlpShape(observation_size, config.hidden, 1, parse_activation(config.activation))),
      action_size_(action_size),
      critic_offset_(actor_.shape().parameter_count() + action_size),
      squashed_(config.squashed()) {}

template <typename Scalar>
void ActorCritic<Scalar>::initialize(Scalar* params, double log_std_init, Rng& rng) const {
  const std::size_t hidden_layers = actor_.shape().layers().size() - 1;
  std::vector<double> actor_gains(hidden_layers, std::sqrt(2.0));
  std::vector<double> critic_gains = actor_gains;
  actor_gains.push_back(0.01);
  critic_gains.push_back(1.0);
  actor_.init_orthogonal(params, actor_gains, rng);
  for (int d = 0; d < action_size_; ++d) params[log_std_offset() + d] = static_cast<Scalar>(log_std_init);
  critic_.init_orthogonal(params + critic_offset_, critic_gains, rng);
}

template <typename Scalar>
const ActorCritic<float>* ActorCritic<Scalar>::actor_critic() const {
  if constexpr (std::is_same_v<Scalar, float>) {
    return this;
  } else {
    return nullptr;  // the double network of the finite-difference tests
  }
}

const ActorCritic<float>& ppo_network(const PolicyView& policy, const char* method) {
  const ActorCritic<float>* network = policy.actor_critic();
  if (network == nullptr) throw RunError(std::string(method) + " runs on PPO's network only");
  return *network;
}

template class ActorCritic<float>;
template class ActorCritic<double>;

}  // namespace otec
