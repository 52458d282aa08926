#include "core/rl/sac_network.hpp"

namespace otec {

template <typename Scalar>
SacNetwork<Scalar>::SacNetwork(int observation_size, const NetworkConfig& config, int action_size)
    : observation_size_(observation_size),
      action_size_(action_size),
      actor_(MlpShape(observation_size, config.hidden, 2 * action_size, parse_activation(config.activation))),
      critic_(MlpShape(observation_size + action_size, config.hidden, 1, parse_activation(config.activation))) {}

template <typename Scalar>
void SacNetwork<Scalar>::initialize(Scalar* params, Rng& rng) const {
  actor_.init_glorot_uniform(params, rng);
  for (int k = 0; k < 2; ++k) critic_.init_glorot_uniform(params + critic_offset(k), rng);
}

template class SacNetwork<float>;
template class SacNetwork<double>;

}  // namespace otec
