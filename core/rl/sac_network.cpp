#include "core/rl/sac_network.hpp"

#include <type_traits>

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

template <typename Scalar>
const SacNetwork<float>* SacNetwork<Scalar>::sac_network() const {
  if constexpr (std::is_same_v<Scalar, float>) {
    return this;
  } else {
    return nullptr;  // the double network of the finite-difference tests
  }
}

SacGaussian sac_gaussian(const SacNetwork<float>& network, const float* params,
                         const Eigen::Ref<const Eigen::MatrixXf>& states, MlpWorkspace<float>& ws) {
  const int actions = network.action_size();
  const auto out = network.actor().forward(params, states, ws);
  const auto low = static_cast<float>(kSacLogStdMin), high = static_cast<float>(kSacLogStdMax);
  SacGaussian g;
  g.mean = out.topRows(actions);
  g.log_std = out.bottomRows(actions).cwiseMax(low).cwiseMin(high);
  g.inside = (out.bottomRows(actions).array() >= low && out.bottomRows(actions).array() <= high).cast<float>();
  return g;
}

Eigen::MatrixXf critic_inputs(const Eigen::Ref<const Eigen::MatrixXf>& observations,
                              const Eigen::Ref<const Eigen::MatrixXf>& actions) {
  Eigen::MatrixXf inputs(observations.rows() + actions.rows(), observations.cols());
  inputs << observations, actions;
  return inputs;
}

template class SacNetwork<float>;
template class SacNetwork<double>;

}  // namespace otec
