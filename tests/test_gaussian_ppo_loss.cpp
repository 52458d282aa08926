// The Gaussian policy's derivatives and the whole PPO minibatch loss against finite
// differences, in double, with samples on both sides of the clip.
#include <catch2/catch.hpp>
#include <cstring>

#include "core/rl/gaussian.hpp"
#include "core/rl/ppo_loss.hpp"

using namespace otec;

TEST_CASE("Gaussian log-prob and entropy gradients match finite differences", "[rl][gradient]") {
  const double action[3] = {0.3, -1.2, 0.8}, mean[3] = {0.1, -0.7, 1.5}, log_std[3] = {-0.3, 0.2, -1.1};
  double d_mean[3], d_log_std[3];
  gaussian_log_prob_gradient(action, mean, log_std, 3, d_mean, d_log_std);
  const double h = 1e-6;
  for (int d = 0; d < 3; ++d) {
    double m[3] = {mean[0], mean[1], mean[2]}, s[3] = {log_std[0], log_std[1], log_std[2]};
    m[d] += h;
    const double mu_up = gaussian_log_prob(action, m, log_std, 3);
    m[d] -= 2 * h;
    CHECK(d_mean[d] == Approx((mu_up - gaussian_log_prob(action, m, log_std, 3)) / (2 * h)).epsilon(1e-7));
    s[d] += h;
    const double s_up = gaussian_log_prob(action, mean, s, 3);
    const double h_up = gaussian_entropy(s, 3);
    s[d] -= 2 * h;
    CHECK(d_log_std[d] == Approx((s_up - gaussian_log_prob(action, mean, s, 3)) / (2 * h)).epsilon(1e-7));
    CHECK((h_up - gaussian_entropy(s, 3)) / (2 * h) == Approx(1.0).epsilon(1e-7));
  }
  // The density itself: a standard normal at 0 in one dimension is 1/√(2π).
  const double zero = 0.0;
  CHECK(gaussian_log_prob(&zero, &zero, &zero, 1) == Approx(-0.5 * std::log(2 * M_PI)));
}

namespace {

struct LossFixture {
  NetworkConfig config{{6, 5}, "relu", 0.0};
  ActorCritic<double> net{4, config};
  Eigen::VectorXd params;
  Eigen::MatrixXd obs, actions;
  Eigen::VectorXd old_lp, adv, ret;
  static constexpr Eigen::Index kBatch = 9;

  LossFixture() : params(net.parameter_count()) {
    Rng rng(5);
    net.initialize(params.data(), 0.0, rng);
    for (Eigen::Index i = 0; i < params.size(); ++i) params[i] += 0.2 * rng.normal();  // away from the init
    obs.resize(4, kBatch);
    actions.resize(3, kBatch);
    old_lp.resize(kBatch);
    adv.resize(kBatch);
    ret.resize(kBatch);
    for (Eigen::Index i = 0; i < obs.size(); ++i) obs.data()[i] = rng.normal();
    for (Eigen::Index i = 0; i < actions.size(); ++i) actions.data()[i] = rng.normal();
    PpoLoss<double> probe(net, kBatch);
    MlpWorkspace<double> ws(net.actor().shape(), kBatch);
    const Eigen::MatrixXd mean = net.actor().forward(params.data(), obs, ws);
    for (Eigen::Index i = 0; i < kBatch; ++i) {
      const double lp =
          gaussian_log_prob(actions.col(i).data(), mean.col(i).data(), params.data() + net.log_std_offset(), 3);
      // Ratios from e^-0.6 to e^0.6: some inside [0.8, 1.2], some clipped on either side.
      old_lp[i] = lp - 0.6 + 1.2 * static_cast<double>(i) / (kBatch - 1) + 0.013;
      adv[i] = (i % 2 == 0 ? 1.0 : -1.0) * (0.5 + rng.uniform());
      ret[i] = rng.normal();
    }
  }
  PpoMinibatch<double> batch() const { return {obs, actions, old_lp, adv, ret}; }
};

}  // namespace

TEST_CASE("PPO loss gradient matches finite differences in both clip branches", "[rl][gradient]") {
  LossFixture f;
  const PpoCoefficients c{0.2, 0.5, 0.01, true};
  PpoLoss<double> loss(f.net, LossFixture::kBatch);
  Eigen::VectorXd analytic = Eigen::VectorXd::Zero(f.params.size());
  const PpoLossTerms terms = loss.evaluate(f.params.data(), f.batch(), c, analytic.data());
  // Both branches are exercised: some ratios are clipped, some are not.
  CHECK(terms.clip_fraction > 0.2);
  CHECK(terms.clip_fraction < 0.8);

  const double h = 1e-6;
  double worst = 0;
  for (Eigen::Index i = 0; i < f.params.size(); ++i) {
    Eigen::VectorXd p = f.params;
    p[i] += h;
    const double up = loss.evaluate(p.data(), f.batch(), c, nullptr).total;
    p[i] -= 2 * h;
    const double numeric = (up - loss.evaluate(p.data(), f.batch(), c, nullptr).total) / (2 * h);
    worst =
        std::max(worst, std::abs(numeric - analytic[i]) / std::max({std::abs(numeric), std::abs(analytic[i]), 1e-6}));
  }
  CHECK(worst < 1e-5);
  // The terms add up as SB3's loss does.
  CHECK(terms.total == Approx(terms.policy_loss + 0.01 * terms.entropy_loss + 0.5 * terms.value_loss));
}

TEST_CASE("clipped samples carry no policy gradient, and the value loss is MSE without ½", "[rl][gradient]") {
  LossFixture f;
  // One sample, ratio e^0.5 > 1.2 with a positive advantage: the clipped branch is the min.
  const Eigen::Index one = 1;
  Eigen::VectorXd old_lp(1), adv(1), ret(1);
  MlpWorkspace<double> ws(f.net.actor().shape(), 1);
  const Eigen::MatrixXd mean = f.net.actor().forward(f.params.data(), f.obs.leftCols(one), ws);
  old_lp[0] =
      gaussian_log_prob(f.actions.col(0).data(), mean.col(0).data(), f.params.data() + f.net.log_std_offset(), 3) - 0.5;
  adv[0] = 2.0;
  ret[0] = 3.0;
  PpoLoss<double> loss(f.net, 1);
  const PpoCoefficients c{0.2, 1.0, 0.0, false};
  Eigen::VectorXd g = Eigen::VectorXd::Zero(f.params.size());
  const PpoMinibatch<double> batch{f.obs.leftCols(one), f.actions.leftCols(one), old_lp, adv, ret};
  const PpoLossTerms terms = loss.evaluate(f.params.data(), batch, c, g.data());
  CHECK(terms.policy_loss == Approx(-1.2 * 2.0));
  CHECK(g.head(f.net.policy_count()).isZero());
  MlpWorkspace<double> cws(f.net.critic().shape(), 1);
  const double v = f.net.critic().forward(f.params.data() + f.net.critic_offset(), f.obs.leftCols(one), cws)(0, 0);
  CHECK(terms.value_loss == Approx((v - 3.0) * (v - 3.0)));
  // The value head's bias gradient is d(V − R)²/dV = 2(V − R).
  CHECK(g[f.params.size() - 1] == Approx(2.0 * (v - 3.0)));
}

TEST_CASE("writing the float gradient over stale values gives the floats of adding it to zeros", "[rl][gemm]") {
  // The paper's network (2 × 256, batch 64), so the products run through core/nn/gemm.
  const NetworkConfig config;
  const ActorCritic<float> net(4, config);
  Rng rng(8);
  Eigen::VectorXf params(net.parameter_count());
  net.initialize(params.data(), 0.0, rng);
  const Eigen::Index batch = 64;
  Eigen::MatrixXf obs(4, batch), actions(3, batch);
  Eigen::VectorXf old_lp(batch), adv(batch), ret(batch);
  for (Eigen::Index i = 0; i < obs.size(); ++i) obs.data()[i] = static_cast<float>(rng.normal());
  for (Eigen::Index i = 0; i < actions.size(); ++i) actions.data()[i] = static_cast<float>(rng.normal());
  for (Eigen::Index i = 0; i < batch; ++i) {
    old_lp[i] = static_cast<float>(rng.normal() - 3.0);
    adv[i] = static_cast<float>(rng.normal());
    ret[i] = static_cast<float>(rng.normal());
  }
  const PpoMinibatch<float> minibatch{obs, actions, old_lp, adv, ret};
  for (const bool value : {true, false}) {
    CAPTURE(value);
    PpoCoefficients c;
    c.value = value;
    PpoLoss<float> loss(net, batch);
    Eigen::VectorXf added = Eigen::VectorXf::Zero(params.size());
    Eigen::VectorXf written = Eigen::VectorXf::Constant(params.size(), 123.0F);
    loss.evaluate(params.data(), minibatch, c, added.data());
    loss.evaluate(params.data(), minibatch, c, written.data(), GradientWrite::overwrite);
    CHECK(std::memcmp(added.data(), written.data(), sizeof(float) * static_cast<std::size_t>(added.size())) == 0);
  }
}
