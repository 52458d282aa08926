#pragma once
// A-GEM's projection checked on random gradients, on either learner: after add_gradient, g never
// points against the memory's reference; `check_reference` looks at each reference. Returns how
// many of the `trials` gradients were projected (random ones point against g_ref about half the time).
#include <catch2/catch.hpp>

#include "core/rl/method_hooks.hpp"

namespace otec::test {

template <typename Agem, typename CheckReference>
int projected_gradients(Agem& agem, const Eigen::VectorXf& parameters, int trials, CheckReference check_reference) {
  Rng rng(8);
  int projected = 0;
  for (int trial = 0; trial < trials; ++trial) {
    Eigen::VectorXf g(parameters.size());
    for (Eigen::Index i = 0; i < g.size(); ++i) g[i] = static_cast<float>(rng.normal());
    const Eigen::VectorXf original = g;
    agem.add_gradient(parameters, g);
    const Eigen::VectorXf& ref = agem.reference_gradient();
    check_reference(ref);
    CHECK(g.cast<double>().dot(ref.cast<double>()) >= -1e-5 * ref.norm() * original.norm());
    projected += g == original ? 0 : 1;
  }
  return projected;
}

}  // namespace otec::test
