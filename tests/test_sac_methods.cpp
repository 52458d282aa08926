// The continual-learning methods' arithmetic on SAC's networks: EWC's Fisher (closed form and
// sampled), MAS's importance and behaviour cloning's term against per-sample loops and finite
// differences written from their definitions, log σ's clip passing nothing.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/cl/behaviour_cloning.hpp"
#include "core/cl/ewc.hpp"
#include "core/cl/mas.hpp"
#include "core/rl/sac_network.hpp"

using namespace otec;

namespace {

constexpr int kObs = 4, kActions = 2;

struct TinySac {
  SacNetwork<float> net{kObs, NetworkConfig{{5, 4}, "tanh", 0.0}, kActions};
  Eigen::VectorXf params;
  TransitionBatch sample{kObs, kActions, 6};
  TinySac() {
    params.resize(net.parameter_count());
    Rng init(11);
    net.initialize(params.data(), init);
    for (Eigen::Index i = 0; i < params.size(); ++i) params[i] += 0.2F * static_cast<float>(init.normal());
    for (Eigen::Index i = 0; i < sample.observations.size(); ++i) {
      sample.observations.data()[i] = static_cast<float>(init.normal());
    }
    for (Eigen::Index i = 0; i < sample.actions.size(); ++i) {
      sample.actions.data()[i] = static_cast<float>(std::tanh(init.normal()));
    }
  }
  // ∂(actor output `row`)/∂θ at state i, alone, by a batch-of-one backward.
  Eigen::VectorXd output_gradient(Eigen::Index i, int row) const {
    MlpWorkspace<float> ws(net.actor().shape(), 1);
    net.actor().forward(params.data(), sample.observations.col(i), ws);
    Eigen::MatrixXf d_out = Eigen::MatrixXf::Zero(2 * kActions, 1);
    d_out(row, 0) = 1.0F;
    Eigen::VectorXf g = Eigen::VectorXf::Zero(params.size());
    net.actor().backward(params.data(), sample.observations.col(i), d_out, ws, g.data());
    return g.cast<double>();
  }
  // ∂Q_k(s_i, a_i)/∂φ_k alone, in the flat layout.
  Eigen::VectorXd critic_gradient(Eigen::Index i, int k) const {
    const Eigen::MatrixXf input = critic_inputs(sample.observations.col(i), sample.actions.col(i));
    MlpWorkspace<float> ws(net.critic().shape(), 1);
    const float* critic = params.data() + net.critic_offset(k);
    net.critic().forward(critic, input, ws);
    Eigen::VectorXf g = Eigen::VectorXf::Zero(params.size());
    net.critic().backward(critic, input, Eigen::MatrixXf::Ones(1, 1), ws, g.data() + net.critic_offset(k));
    return g.cast<double>();
  }
  Eigen::MatrixXf outputs() const {
    MlpWorkspace<float> ws(net.actor().shape(), sample.observations.cols());
    return net.actor().forward(params.data(), sample.observations, ws);
  }
};

double relative_gap(const Eigen::VectorXf& got, const Eigen::VectorXd& want) {
  return (got.cast<double>() - want).cwiseAbs().maxCoeff() / want.cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("EWC's closed-form Fisher on SAC is Σ_d (∂μ_d)²/σ_d² + 2(∂log σ_d)² per state, critics (∂Q_k)²",
          "[cl][ewc][sac]") {
  const TinySac t;
  const Eigen::MatrixXf out = t.outputs();
  Eigen::VectorXd brute = Eigen::VectorXd::Zero(t.params.size());
  for (Eigen::Index i = 0; i < t.sample.observations.cols(); ++i) {
    for (int d = 0; d < kActions; ++d) {
      const double sigma = std::exp(static_cast<double>(out(kActions + d, i)));
      brute +=
          t.output_gradient(i, d).cwiseAbs2() / (sigma * sigma) + 2.0 * t.output_gradient(i, kActions + d).cwiseAbs2();
    }
    for (int k = 0; k < 2; ++k) brute += t.critic_gradient(i, k).cwiseAbs2();
  }
  brute /= static_cast<double>(t.sample.observations.cols());
  const Eigen::VectorXf actor_only = analytic_fisher(t.net, t.params, t.sample, false);
  const Eigen::VectorXf with_critics = analytic_fisher(t.net, t.params, t.sample, true);
  CHECK(relative_gap(with_critics, brute) < 1e-5);
  CHECK(actor_only.head(t.net.actor_count()) == with_critics.head(t.net.actor_count()));
  CHECK(actor_only.tail(t.params.size() - t.net.actor_count()).isZero());
  // A mutated term fails: without the factor 2 on log σ the Fisher is another.
  Eigen::VectorXd without_two = brute;
  for (Eigen::Index i = 0; i < t.sample.observations.cols(); ++i) {
    for (int d = 0; d < kActions; ++d) {
      without_two -= t.output_gradient(i, kActions + d).cwiseAbs2() / static_cast<double>(t.sample.observations.cols());
    }
  }
  CHECK(relative_gap(with_critics, without_two) > 1e-2);
}

TEST_CASE("EWC's sampled Fisher on SAC averages to the closed form", "[cl][ewc][sac]") {
  TinySac t;
  // Each of the six states 4000 times: the mean of (∂ log π(ã|s)/∂θ)² over ã ~ π converges.
  TransitionBatch many(kObs, kActions, 6 * 4000);
  for (Eigen::Index c = 0; c < many.observations.cols(); ++c) {
    many.observations.col(c) = t.sample.observations.col(c % 6);
    many.actions.col(c) = t.sample.actions.col(c % 6);
  }
  Rng rng(5);
  const Eigen::VectorXf sampled = diagonal_fisher(t.net, t.params, many, rng, false);
  const Eigen::VectorXf exact = analytic_fisher(t.net, t.params, t.sample, false);
  const Eigen::Index actor = t.net.actor_count();
  CHECK((sampled.head(actor) - exact.head(actor)).cwiseAbs().maxCoeff() < 0.05 * exact.head(actor).maxCoeff());
  CHECK(sampled.tail(t.params.size() - actor).isZero());
}

TEST_CASE("MAS's importance on SAC is the mean of |∂(‖μ‖² + ‖log σ‖²)/∂θ| and |∂Q_k²/∂φ_k|, state by state",
          "[cl][mas][sac]") {
  const TinySac t;
  const Eigen::MatrixXf out = t.outputs();
  Eigen::VectorXd brute = Eigen::VectorXd::Zero(t.params.size());
  for (Eigen::Index i = 0; i < t.sample.observations.cols(); ++i) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(t.params.size());
    for (int r = 0; r < 2 * kActions; ++r) g += 2.0 * static_cast<double>(out(r, i)) * t.output_gradient(i, r);
    brute += g.cwiseAbs();
    for (int k = 0; k < 2; ++k) {
      const Eigen::MatrixXf input = critic_inputs(t.sample.observations.col(i), t.sample.actions.col(i));
      MlpWorkspace<float> ws(t.net.critic().shape(), 1);
      const double q = t.net.critic().forward(t.params.data() + t.net.critic_offset(k), input, ws)(0, 0);
      brute += (2.0 * q * t.critic_gradient(i, k)).cwiseAbs();
    }
  }
  brute /= static_cast<double>(t.sample.observations.cols());
  CHECK(relative_gap(mas_importance(t.net, t.params, t.sample, true), brute) < 1e-5);
}

TEST_CASE("log σ held by SAC's clip passes nothing to EWC, MAS or behaviour cloning", "[cl][sac]") {
  TinySac t;
  // The log σ head's biases far above the clip (2): every state's log σ is clipped.
  const DenseLayer& head = t.net.actor().shape().layers().back();
  for (int d = 0; d < kActions; ++d) t.params[head.bias_offset + kActions + d] = 50.0F;
  const Eigen::VectorXf fisher = analytic_fisher(t.net, t.params, t.sample, false);
  const Eigen::VectorXf omega = mas_importance(t.net, t.params, t.sample, false);
  Eigen::MatrixXf samples(kObs + 2 * kActions, t.sample.observations.cols());
  samples << t.sample.observations, Eigen::MatrixXf::Zero(2 * kActions, t.sample.observations.cols());
  MlpWorkspace<float> ws(t.net.actor().shape(), samples.cols());
  Eigen::MatrixXf d_output(2 * kActions, samples.cols());
  Eigen::VectorXf gradient = Eigen::VectorXf::Zero(t.params.size());
  behaviour_cloning_loss(t.net, t.params.data(), samples, 1.0, CloningLoss::mse, ws, d_output, gradient.data());
  for (int d = 0; d < kActions; ++d) {
    const Eigen::Index bias = head.bias_offset + kActions + d;
    CHECK(fisher[bias] == 0.0F);
    CHECK(omega[bias] == 0.0F);
    CHECK(gradient[bias] == 0.0F);
  }
  CHECK(fisher[head.bias_offset] > 0.0F);  // μ's bias still counts
}

TEST_CASE("behaviour cloning's term on SAC matches finite differences, MSE and KL", "[cl][bc][sac][gradient]") {
  const CloningLoss kind = GENERATE(CloningLoss::mse, CloningLoss::kl);
  INFO((kind == CloningLoss::kl ? "kl" : "mse"));
  const TinySac t;
  Eigen::MatrixXf samples(kObs + 2 * kActions, t.sample.observations.cols());
  samples.topRows(kObs) = t.sample.observations;
  for (Eigen::Index i = 0; i < samples.cols(); ++i) {
    for (Eigen::Index r = 0; r < 2 * kActions; ++r)
      samples(kObs + r, i) = 0.1F * static_cast<float>((i + r) % 5) - 0.2F;
  }
  MlpWorkspace<float> ws(t.net.actor().shape(), samples.cols());
  Eigen::MatrixXf d_output(2 * kActions, samples.cols());
  Eigen::VectorXf gradient = Eigen::VectorXf::Zero(t.params.size());
  const double lambda = 2.0;
  const double loss =
      behaviour_cloning_loss(t.net, t.params.data(), samples, lambda, kind, ws, d_output, gradient.data());
  // The loss from its definition on the double network of the same shape.
  const SacNetwork<double> net64(kObs, NetworkConfig{{5, 4}, "tanh", 0.0}, kActions);
  const Eigen::MatrixXd samples64 = samples.cast<double>();
  MlpWorkspace<double> ws64(net64.actor().shape(), samples.cols());
  auto loss64 = [&](const Eigen::VectorXd& p) {
    const Eigen::MatrixXd out = net64.actor().forward(p.data(), samples64.topRows(kObs), ws64);
    double total = 0.0;
    for (Eigen::Index b = 0; b < samples.cols(); ++b) {
      for (Eigen::Index d = 0; d < kActions; ++d) {
        const double mu = out(d, b), log_s = std::clamp(out(kActions + d, b), kSacLogStdMin, kSacLogStdMax);
        const double mu_star = samples64(kObs + d, b), log_s_star = samples64(kObs + kActions + d, b);
        const double s = std::exp(log_s), s_star = std::exp(log_s_star);
        total += kind == CloningLoss::kl
                     ? std::log(s / s_star) + (s_star * s_star + (mu - mu_star) * (mu - mu_star)) / (2 * s * s) - 0.5
                     : (mu - mu_star) * (mu - mu_star) + (log_s - log_s_star) * (log_s - log_s_star);
      }
    }
    return lambda * total / static_cast<double>(samples.cols());
  };
  const Eigen::VectorXd params64 = t.params.cast<double>();
  CHECK(loss64(params64) == Approx(loss).epsilon(1e-5));
  for (Eigen::Index i = 0; i < t.net.actor_count(); i += 2) {
    Eigen::VectorXd plus = params64, minus = params64;
    plus[i] += 1e-6;
    minus[i] -= 1e-6;
    INFO("parameter " << i);
    CHECK(gradient[i] == Approx((loss64(plus) - loss64(minus)) / 2e-6).epsilon(1e-3).margin(1e-6));
  }
  CHECK(gradient.tail(t.params.size() - t.net.actor_count()).isZero());  // the critics are not involved
}
