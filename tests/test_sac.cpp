// SAC's losses against a hand computation and finite differences (in double), the target
// networks' Polyak step and the replay buffer's three policies.
#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>

#include "core/common/rng.hpp"
#include "core/rl/gaussian.hpp"
#include "core/rl/replay_buffer.hpp"
#include "core/rl/sac_agent.hpp"
#include "core/rl/sac_loss.hpp"

using namespace otec;

namespace {

constexpr int kObs = 3, kActions = 2;
constexpr Eigen::Index kBatch = 7;

// A small SAC network (one hidden layer of 5, tanh: smooth for the finite differences) away from
// its initialization, a minibatch with one terminal transition, and fixed noise.
struct SacFixture {
  NetworkConfig config{{5}, "tanh", 0.0, "tanh_gaussian"};
  SacNetwork<double> net{kObs, config, kActions};
  Eigen::VectorXd params, target;
  Eigen::MatrixXd obs, actions, next_obs, noise, next_noise;
  Eigen::VectorXd rewards, terminals;
  double log_alpha = -0.7;
  SacCoefficients c{0.9, -2.0};

  SacFixture()
      : params(net.parameter_count()),
        target(2 * net.critic_count()),
        obs(kObs, kBatch),
        actions(kActions, kBatch),
        next_obs(kObs, kBatch),
        noise(kActions, kBatch),
        next_noise(kActions, kBatch),
        rewards(kBatch),
        terminals(Eigen::VectorXd::Zero(kBatch)) {
    Rng rng(17);
    net.initialize(params.data(), rng);
    for (Eigen::Index i = 0; i < params.size(); ++i) params[i] += 0.3 * rng.normal();
    target = params.tail(target.size());
    for (Eigen::Index i = 0; i < target.size(); ++i) target[i] += 0.2 * rng.normal();
    for (Eigen::MatrixXd* m : {&obs, &next_obs, &noise, &next_noise}) {
      for (Eigen::Index i = 0; i < m->size(); ++i) m->data()[i] = rng.normal();
    }
    for (Eigen::Index i = 0; i < actions.size(); ++i) actions.data()[i] = 2.0 * rng.uniform() - 1.0;
    for (Eigen::Index i = 0; i < kBatch; ++i) rewards[i] = rng.normal();
    terminals[3] = 1.0;
  }
  SacMinibatch<double> batch() const { return {obs, actions, rewards, next_obs, terminals, noise, next_noise}; }
};

// One hidden tanh layer written out: W₂·tanh(W₁x + b₁) + b₂, from the flat layout (column-major
// weights, then biases), independent of Mlp.
Eigen::VectorXd by_hand(const double* p, const Eigen::VectorXd& x, int hidden, int outputs) {
  const auto in = x.size();
  const Eigen::Map<const Eigen::MatrixXd> w1(p, hidden, in);
  const Eigen::Map<const Eigen::VectorXd> b1(p + hidden * in, hidden);
  const Eigen::Map<const Eigen::MatrixXd> w2(p + hidden * in + hidden, outputs, hidden);
  const Eigen::Map<const Eigen::VectorXd> b2(p + hidden * in + hidden + outputs * hidden, outputs);
  return w2 * (w1 * x + b1).array().tanh().matrix() + b2;
}

}  // namespace

TEST_CASE("SAC's critic loss uses the entropy-regularized clipped double-Q target with the terminal mask",
          "[rl][sac]") {
  SacFixture f;
  SacLoss<double> loss(f.net, kBatch);
  const SacLossTerms terms = loss.evaluate(f.params.data(), f.target.data(), f.log_alpha, f.batch(), f.c, nullptr);
  const double alpha = std::exp(f.log_alpha);
  double q_loss = 0.0;
  for (Eigen::Index i = 0; i < kBatch; ++i) {
    // ã′ = tanh(μ + σε′), log π(ã′|s′) = Σ −½ε′² − log σ − ½ log 2π − log(1 − ã′²).
    const Eigen::VectorXd out = by_hand(f.params.data(), f.next_obs.col(i), 5, 2 * kActions);
    Eigen::VectorXd x(kObs + kActions);
    x.head(kObs) = f.next_obs.col(i);
    double log_prob = 0.0;
    for (int d = 0; d < kActions; ++d) {
      const double log_std = std::clamp(out[kActions + d], -20.0, 2.0), e = f.next_noise(d, i);
      const double a = std::tanh(out[d] + std::exp(log_std) * e);
      x[kObs + d] = a;
      log_prob += -0.5 * e * e - log_std - 0.5 * std::log(2 * M_PI) - std::log(1 - a * a);
    }
    const double q1_next = by_hand(f.target.data(), x, 5, 1)[0];
    const double q2_next = by_hand(f.target.data() + f.net.critic_count(), x, 5, 1)[0];
    const double y = f.rewards[i] + f.c.gamma * (1 - f.terminals[i]) * (std::min(q1_next, q2_next) - alpha * log_prob);
    Eigen::VectorXd sa(kObs + kActions);
    sa << f.obs.col(i), f.actions.col(i);
    for (int k = 0; k < 2; ++k) {
      const double q = by_hand(f.params.data() + f.net.critic_offset(k), sa, 5, 1)[0];
      q_loss += 0.5 * (q - y) * (q - y) / kBatch;
    }
  }
  CHECK(terms.q_loss == Approx(q_loss).epsilon(1e-12));

  // The terminal transition's s′ does not enter its target; another's does.
  SacFixture moved;
  moved.next_obs.col(3).setConstant(5.0);
  SacLoss<double> again(moved.net, kBatch);
  CHECK(again.evaluate(moved.params.data(), moved.target.data(), moved.log_alpha, moved.batch(), moved.c, nullptr)
            .q_loss == Approx(terms.q_loss).epsilon(1e-14));
  moved.next_obs.col(2).setConstant(5.0);
  CHECK(again.evaluate(moved.params.data(), moved.target.data(), moved.log_alpha, moved.batch(), moved.c, nullptr)
            .q_loss != Approx(terms.q_loss).epsilon(1e-6));
}

TEST_CASE("SAC's actor, critic and temperature gradients match finite differences", "[rl][sac][gradient]") {
  SacFixture f;
  SacLoss<double> loss(f.net, kBatch);
  Eigen::VectorXd analytic = Eigen::VectorXd::Constant(f.params.size(), 99.0);  // overwritten, not added to
  const SacLossTerms terms =
      loss.evaluate(f.params.data(), f.target.data(), f.log_alpha, f.batch(), f.c, analytic.data());
  const double h = 1e-6;
  double worst_actor = 0, worst_critic = 0;
  for (Eigen::Index i = 0; i < f.params.size(); ++i) {
    const bool actor = i < f.net.actor_count();
    const auto at = [&](double shift) {
      Eigen::VectorXd p = f.params;
      p[i] += shift;
      const SacLossTerms t = loss.evaluate(p.data(), f.target.data(), f.log_alpha, f.batch(), f.c, nullptr);
      return actor ? t.actor_loss : t.q_loss;  // each part of the vector is its own loss's gradient
    };
    const double numeric = (at(h) - at(-h)) / (2 * h);
    const double error = std::abs(numeric - analytic[i]) / std::max({std::abs(numeric), std::abs(analytic[i]), 1e-6});
    (actor ? worst_actor : worst_critic) = std::max(actor ? worst_actor : worst_critic, error);
  }
  CHECK(worst_actor < 1e-5);
  CHECK(worst_critic < 1e-5);
  // The actor's gradient is not zero (the test would pass vacuously otherwise).
  CHECK(analytic.head(f.net.actor_count()).norm() > 1e-3);

  // L_α's derivative in log α, with log π held constant as a stop-gradient.
  const auto alpha_loss = [&](double log_alpha) {
    return loss.evaluate(f.params.data(), f.target.data(), log_alpha, f.batch(), f.c, nullptr).alpha_loss;
  };
  // L_α = −log α·(mean log π + H̄) is linear in log α once log π is fixed, so the difference is exact.
  CHECK((alpha_loss(f.log_alpha + h) - alpha_loss(f.log_alpha - h)) / (2 * h) ==
        Approx(terms.d_log_alpha).epsilon(1e-7));
  CHECK(terms.d_log_alpha == Approx(terms.entropy - f.c.target_entropy).epsilon(1e-12));
}

TEST_CASE("log σ's clip passes no gradient to the actor outside [−20, 2]", "[rl][sac][gradient]") {
  SacFixture f;
  // The log σ head's bias of control 0 far above the clip: that output is at the bound for every sample.
  const DenseLayer& head = f.net.actor().shape().layers().back();
  f.params[head.bias_offset + kActions] = 40.0;
  SacLoss<double> loss(f.net, kBatch);
  Eigen::VectorXd analytic(f.params.size());
  loss.evaluate(f.params.data(), f.target.data(), f.log_alpha, f.batch(), f.c, analytic.data());
  CHECK(analytic[head.bias_offset + kActions] == 0.0);
  CHECK(analytic[head.bias_offset + kActions + 1] != 0.0);
}

TEST_CASE("a SAC gradient step moves the targets by Polyak averaging", "[rl][sac]") {
  NetworkConfig network{{8}, "relu", 0.0, "tanh_gaussian"};
  SacConfig sac;
  sac.batch_size = 4;
  sac.buffer_size = 16;
  SacAgent agent(kObs, kActions, network, sac, 3);
  // At construction the targets are the critics.
  CHECK(agent.target_parameters() == agent.parameters().tail(agent.target_parameters().size()));
  Rng rng(4);
  for (int t = 0; t < 10; ++t) {
    const float s[kObs] = {0.1F * t, -0.2F, 0.3F}, a[kActions] = {0.5F, -0.5F}, s2[kObs] = {0.2F, 0.1F * t, 0.0F};
    agent.replay().store(s, a, 1.0F - 0.1F * t, s2, t == 9, rng);
  }
  for (int step = 0; step < 3; ++step) {
    const Eigen::VectorXf before = agent.target_parameters();
    const Eigen::VectorXf critics_before = agent.parameters().tail(before.size());
    SacUpdateStats stats;
    agent.gradient_step(nullptr, stats);
    const Eigen::VectorXf critics = agent.parameters().tail(before.size());
    CHECK((critics - critics_before).norm() > 0.0F);  // the critics moved
    const Eigen::VectorXf expected = 0.995F * before + 0.005F * critics;
    CHECK((agent.target_parameters() - expected).cwiseAbs().maxCoeff() <= 1e-6F * expected.cwiseAbs().maxCoeff());
  }
}

TEST_CASE("the replay buffer resets, keeps or samples a reservoir across tasks", "[rl][sac]") {
  const auto fill = [](ReplayBuffer& buffer, int from, int to, Rng& rng) {
    for (int t = from; t < to; ++t) {
      const float s = static_cast<float>(t), a = 0.0F;
      buffer.store(&s, &a, static_cast<float>(t), &s, false, rng);
    }
  };
  const auto rewards = [](const ReplayBuffer& buffer) { return buffer.state().rewards; };
  Rng rng(9);

  ReplayBuffer reset(1, 1, 5, ReplayPolicy::reset);
  fill(reset, 0, 3, rng);
  reset.start_task();
  CHECK(reset.size() == 0);
  CHECK(reset.seen() == 3);

  ReplayBuffer keep(1, 1, 5, ReplayPolicy::keep);
  fill(keep, 0, 3, rng);
  keep.start_task();
  fill(keep, 3, 8, rng);  // a ring: 5, 6, 7 overwrote 0, 1, 2
  const Eigen::VectorXf kept = rewards(keep);
  CHECK(std::vector<float>(kept.data(), kept.data() + kept.size()) == std::vector<float>{5, 6, 7, 3, 4});

  // Algorithm R keeps each of the t transitions with probability capacity/t: the kept ones'
  // mean index is (t − 1)/2 in expectation, with the sample's standard error ≈ 2900/√100 ≈ 290.
  ReplayBuffer reservoir(1, 1, 100, ReplayPolicy::reservoir);
  fill(reservoir, 0, 10000, rng);
  CHECK(reservoir.size() == 100);
  CHECK(reservoir.seen() == 10000);
  CHECK(rewards(reservoir).mean() == Approx(4999.5).margin(4 * 290.0));
  CHECK(rewards(reservoir).maxCoeff() > 5000.0F);  // not frozen at the first 100

  // The state round-trips, and the restored buffer draws the same minibatches.
  ReplayBuffer restored(1, 1, 100, ReplayPolicy::reservoir);
  restored.restore(reservoir.state());
  TransitionBatch a(1, 1, 16), b(1, 1, 16);
  Rng r1(2), r2(2);
  reservoir.sample(r1, a);
  restored.sample(r2, b);
  CHECK(a.rewards == b.rewards);
  CHECK_THROWS_AS(ReplayBuffer(2, 1, 100, ReplayPolicy::keep).restore(reservoir.state()), std::invalid_argument);
}
