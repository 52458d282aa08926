// EWC: the Fisher against a per-sample loop, the penalty gradient against finite
// differences, the Fisher modes, λ = 0 ≡ PPO, and a huge λ holding the actor at θ*.
#include <catch2/catch.hpp>
#include <cstring>

#include "core/cl/ewc.hpp"
#include "core/experiment/sweep.hpp"
#include "core/rl/gaussian.hpp"

namespace {
constexpr int kActionSize = 3;  // the paper's plant: f, p, τ
}  // namespace

using namespace otec;

namespace {

const std::string kSmoke = std::string(OTEC_SOURCE_DIR) + "/configs/smoke.yaml";

Eigen::VectorXf vec(std::initializer_list<float> values) {
  Eigen::VectorXf v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (float x : values) v[i++] = x;
  return v;
}

}  // namespace

TEST_CASE("the diagonal Fisher equals the mean of per-sample squared gradients of log π", "[cl][ewc][fisher]") {
  const ActorCritic<float> net(4, NetworkConfig{{5, 4}, "tanh", -0.3}, kActionSize);
  Eigen::VectorXf params(net.parameter_count());
  Rng init(9);
  net.initialize(params.data(), -0.3, init);
  for (Eigen::Index i = 0; i < params.size(); ++i) params[i] += 0.3f * static_cast<float>(init.normal());
  Eigen::MatrixXf states(4, 6);
  for (Eigen::Index i = 0; i < states.size(); ++i) states.data()[i] = static_cast<float>(init.normal());

  Rng rng(5), replay(5);
  const Eigen::VectorXf fisher = diagonal_fisher(net, params, states, rng, false);

  // Brute force: one sample at a time, the full gradient of log π(a|s), squared.
  Eigen::VectorXd brute = Eigen::VectorXd::Zero(params.size());
  const float* log_std = params.data() + net.log_std_offset();
  for (Eigen::Index i = 0; i < states.cols(); ++i) {
    MlpWorkspace<float> ws(net.actor().shape(), 1);
    const Eigen::MatrixXf mean = net.actor().forward(params.data(), states.col(i), ws);
    float action[3], dmu[3], dls[3];
    for (int d = 0; d < 3; ++d) action[d] = mean(d, 0) + std::exp(log_std[d]) * static_cast<float>(replay.normal());
    gaussian_log_prob_gradient(action, mean.data(), log_std, 3, dmu, dls);
    Eigen::VectorXf g = Eigen::VectorXf::Zero(params.size());
    net.actor().backward(params.data(), states.col(i), Eigen::Map<Eigen::MatrixXf>(dmu, 3, 1), ws, g.data());
    for (int d = 0; d < 3; ++d) g[net.log_std_offset() + d] = dls[d];
    brute += g.cast<double>().cwiseAbs2();
  }
  brute /= static_cast<double>(states.cols());
  CHECK((fisher.cast<double>() - brute).cwiseAbs().maxCoeff() < 1e-5 * brute.cwiseAbs().maxCoeff());
  CHECK(fisher.tail(params.size() - net.policy_count()).isZero());  // the critic is free by default
  CHECK(fisher.head(net.policy_count()).maxCoeff() > 0);

  Rng again(5);
  const Eigen::VectorXf with_critic = diagonal_fisher(net, params, states, again, true);
  CHECK(with_critic.head(net.policy_count()) == fisher.head(net.policy_count()));
  CHECK(with_critic.tail(params.size() - net.policy_count()).maxCoeff() > 0);
}

TEST_CASE("EWC penalty λ·ΣF(θ−θ*)² and its gradient 2λF(θ−θ*), checked by finite differences", "[cl][ewc][gradient]") {
  Ewc ewc(10.0, EwcConfig{});
  ewc.consolidate(vec({0.5f, 0.0f, 2.0f, 1.0f}), vec({1.0f, 2.0f, -1.0f, 0.5f}));
  const Eigen::VectorXf theta = vec({1.5f, -1.0f, 0.0f, 0.25f});
  CHECK(ewc.penalty(theta) == Approx(10.0 * (0.5 * 0.25 + 0 + 2.0 * 1.0 + 1.0 * 0.0625)));
  Eigen::VectorXf gradient = Eigen::VectorXf::Zero(4);
  ewc.add_gradient(theta, gradient);
  for (Eigen::Index i = 0; i < 4; ++i) {
    Eigen::VectorXf up = theta, down = theta;
    up[i] += 0.125f;
    down[i] -= 0.125f;  // central differences are exact for a quadratic
    CHECK(gradient[i] == Approx((ewc.penalty(up) - ewc.penalty(down)) / 0.25).epsilon(1e-6));
  }
  // λ = 0 leaves the gradient untouched, bit for bit.
  Ewc off(0.0, EwcConfig{});
  off.consolidate(vec({1, 1, 1, 1}), vec({0, 0, 0, 0}));
  Eigen::VectorXf g = vec({-0.0f, 1e-30f, 3.0f, 4.0f});
  const Eigen::VectorXf before = g;
  off.add_gradient(theta, g);
  CHECK(std::memcmp(g.data(), before.data(), sizeof(float) * 4) == 0);
}

TEST_CASE("Fisher modes on a hand-made two-task example", "[cl][ewc]") {
  const Eigen::VectorXf f1 = vec({1, 2}), t1 = vec({0, 0}), f2 = vec({3, 0.5f}), t2 = vec({1, 1});
  const Eigen::VectorXf theta = vec({2, 3});
  auto make = [&](const std::string& mode) {
    EwcConfig c;
    c.fisher = mode;
    c.online_decay = 0.5;
    Ewc ewc(1.0, c);
    ewc.consolidate(f1, t1);
    ewc.consolidate(f2, t2);
    return ewc;
  };
  const Ewc sum = make("sum");
  REQUIRE(sum.anchors().size() == 1);
  CHECK(sum.anchors()[0].fisher == vec({4, 2.5f}));
  CHECK(sum.anchors()[0].parameters == t2);
  CHECK(sum.penalty(theta) == Approx(4 * 1 + 2.5 * 4));
  const Ewc replace = make("replace");
  CHECK(replace.anchors()[0].fisher == f2);
  CHECK(replace.penalty(theta) == Approx(3 * 1 + 0.5 * 4));
  const Ewc online = make("online");
  CHECK(online.anchors()[0].fisher == vec({3.5f, 1.5f}));
  CHECK(online.penalty(theta) == Approx(3.5 * 1 + 1.5 * 4));
  Ewc separate = make("separate");
  REQUIRE(separate.anchors().size() == 2);
  CHECK(separate.penalty(theta) == Approx((1 * 4 + 2 * 9) + (3 * 1 + 0.5 * 4)));
  Eigen::VectorXf g = Eigen::VectorXf::Zero(2);
  separate.add_gradient(theta, g);
  CHECK(g[0] == Approx(2 * (1 * 2 + 3 * 1)));
  CHECK(g[1] == Approx(2 * (2 * 3 + 0.5 * 2)));
  CHECK_THROWS(Ewc(1.0, EwcConfig{"average", "monte_carlo", 1.0, false}));
}

TEST_CASE("PPO+EWC with λ = 0 is the PPO baseline bit for bit", "[cl][ewc][determinism]") {
  const Config config = load_config(kSmoke);
  const ExperimentData data = prepare_experiment(config);
  const std::vector<std::size_t> tasks = {0, 1, 2, 3};
  Eigen::VectorXf ppo_params, ewc_params;
  RunObserver keep_ppo, keep_ewc;
  keep_ppo.task_done = [&](const TaskSnapshot& t) { ppo_params = t.agent.parameters(); };
  keep_ewc.task_done = [&](const TaskSnapshot& t) { ewc_params = t.agent.parameters(); };
  const RunResult ppo = run_protocol(config, data, {"ppo", 0, 7}, tasks, nullptr, keep_ppo);
  Ewc ewc(0.0, settings<EwcConfig>(config, "ewc"));
  const RunResult zero = run_protocol(config, data, {"ppo_ewc", 0, 7}, tasks, &ewc, keep_ewc);
  CHECK(ppo.rewards == zero.rewards);
  REQUIRE(ppo_params.size() == ewc_params.size());
  CHECK(std::memcmp(ppo_params.data(), ewc_params.data(),
                    sizeof(float) * static_cast<std::size_t>(ppo_params.size())) == 0);
  CHECK(ewc.anchors().size() == 1);  // the Fisher was computed, just not applied
}

TEST_CASE("with λ = 1e7 the actor stays at θ* through a later task, while PPO drifts away", "[cl][ewc]") {
  const Config config = load_config(kSmoke, {"experiment.timesteps_per_task=512"});
  const ExperimentData data = prepare_experiment(config);
  auto drift = [&](const std::string& method, double lambda) {
    std::vector<Eigen::VectorXf> after;
    RunObserver observer;
    observer.task_done = [&after](const TaskSnapshot& t) { after.push_back(t.agent.parameters()); };
    const RunSpec spec{method, lambda, 11};
    const auto hooks = make_method_hooks(spec, config);
    run_protocol(config, data, spec, {0, 3}, hooks.get(), observer);
    const ActorCritic<float> net(4, config.network, kActionSize);
    return (after[1] - after[0]).head(net.policy_count()).cwiseAbs().maxCoeff();
  };
  const float ppo = drift("ppo", 0.0);
  const float ewc = drift("ppo_ewc", 1e7);
  INFO("max |θ − θ*| over the actor: PPO " << ppo << ", EWC " << ewc);
  CHECK(ewc < 0.01f);
  CHECK(ewc < 0.2f * ppo);
}
