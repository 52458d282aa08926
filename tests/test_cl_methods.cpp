// The continual-learning methods beside EWC (docs/methods.md): MAS's importance against a
// per-sample loop, SI's path integral against a hand-computed one, the penalty's gradient
// against finite differences, λ = 0 ≡ PPO bit for bit, a huge λ holding the parameters at
// their anchor, and the state a checkpoint keeps.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>

#include "core/cl/agem.hpp"
#include "core/cl/behaviour_cloning.hpp"
#include "core/cl/l2.hpp"
#include "core/cl/l2_init.hpp"
#include "core/cl/mas.hpp"
#include "core/cl/si.hpp"
#include "core/experiment/method_table.hpp"
#include "core/experiment/sweep.hpp"
#include "core/rl/sac_agent.hpp"
#include "tests/agem_check.hpp"

namespace {
constexpr int kActionSize = 3;  // the paper's plant: f, p, τ
}  // namespace

using namespace otec;

namespace {

const std::string kSmoke = std::string(OTEC_SOURCE_DIR) + "/configs/smoke.yaml";

// The names of the table's methods that `keep` selects: the tests below run on every method
// of a kind, so a new table entry is covered without editing them.
template <typename Keep>
std::vector<std::string> methods_where(Keep keep) {
  std::vector<std::string> names;
  for (const MethodInfo& m : known_methods()) {
    if (keep(m)) names.push_back(m.name);
  }
  return names;
}
std::vector<std::string> methods_with_strength() {
  return methods_where([](const MethodInfo& m) { return m.strength != nullptr; });
}
// The methods on PPO that anchor parameters: every one with a strength but behaviour cloning,
// which anchors the actor's outputs instead (its own test is below); SAC's hold against SAC's
// own drift in tests/test_sac_agent.cpp.
std::vector<std::string> parameter_anchoring_methods() {
  return methods_where(
      [](const MethodInfo& m) { return m.strength != nullptr && m.section != "bc" && m.learner == LearnerKind::ppo; });
}

struct TinyNet {
  ActorCritic<float> net{4, NetworkConfig{{5, 4}, "tanh", -0.3}, kActionSize};
  Eigen::VectorXf params;
  Eigen::MatrixXf states{4, 6};
  TinyNet() {
    params.resize(net.parameter_count());
    Rng init(9);
    net.initialize(params.data(), -0.3, init);
    for (Eigen::Index i = 0; i < params.size(); ++i) params[i] += 0.3F * static_cast<float>(init.normal());
    for (Eigen::Index i = 0; i < states.size(); ++i) states.data()[i] = static_cast<float>(init.normal());
  }
};

}  // namespace

TEST_CASE("MAS importance is the mean over states of |∂(‖μ‖² + ‖log σ‖²)/∂θ|, sample by sample", "[cl][mas]") {
  const TinyNet t;
  const Eigen::VectorXf omega = mas_importance(t.net, t.params, t.states, false);

  Eigen::VectorXd brute = Eigen::VectorXd::Zero(t.params.size());
  for (Eigen::Index i = 0; i < t.states.cols(); ++i) {
    MlpWorkspace<float> ws(t.net.actor().shape(), 1);
    const Eigen::MatrixXf mean = t.net.actor().forward(t.params.data(), t.states.col(i), ws);
    Eigen::VectorXf g = Eigen::VectorXf::Zero(t.params.size());
    const Eigen::MatrixXf d_mean = 2.0F * mean;
    t.net.actor().backward(t.params.data(), t.states.col(i), d_mean, ws, g.data());
    for (int d = 0; d < kActionSize; ++d) {
      g[t.net.log_std_offset() + d] = 2.0F * t.params[t.net.log_std_offset() + d];
    }
    brute += g.cast<double>().cwiseAbs();
  }
  brute /= static_cast<double>(t.states.cols());
  CHECK((omega.cast<double>() - brute).cwiseAbs().maxCoeff() < 1e-5 * brute.maxCoeff());
  CHECK(omega.tail(t.params.size() - t.net.policy_count()).isZero());
  CHECK(omega.head(t.net.policy_count()).minCoeff() >= 0);

  // With the critic: |∂V²/∂φ| per sample, the policy part unchanged.
  const Eigen::VectorXf with_critic = mas_importance(t.net, t.params, t.states, true);
  CHECK(with_critic.head(t.net.policy_count()) == omega.head(t.net.policy_count()));
  Eigen::VectorXd critic_brute = Eigen::VectorXd::Zero(t.params.size() - t.net.critic_offset());
  const float* critic = t.params.data() + t.net.critic_offset();
  for (Eigen::Index i = 0; i < t.states.cols(); ++i) {
    MlpWorkspace<float> ws(t.net.critic().shape(), 1);
    const Eigen::MatrixXf value = t.net.critic().forward(critic, t.states.col(i), ws);
    Eigen::VectorXf g = Eigen::VectorXf::Zero(critic_brute.size());
    const Eigen::MatrixXf d_value = 2.0F * value;
    t.net.critic().backward(critic, t.states.col(i), d_value, ws, g.data());
    critic_brute += g.cast<double>().cwiseAbs();
  }
  critic_brute /= static_cast<double>(t.states.cols());
  CHECK((with_critic.tail(critic_brute.size()).cast<double>() - critic_brute).cwiseAbs().maxCoeff() <
        1e-5 * critic_brute.maxCoeff());
}

TEST_CASE("SI's ω is the path integral −Σ g·Δθ, and Ω = relu(ω / (Δθ² + ξ)), on a quadratic", "[cl][si]") {
  // Loss ½ Σ a_i θ_i² by plain gradient steps θ ← θ − η·aθ: per step −g·Δθ = η(a_i θ_i)², so
  // ω_i = η a_i² θ0_i² Σ_{t<T} (1 − η a_i)^{2t}, and θ_end = θ0 (1 − η a_i)^T.
  const TinyNet t;
  const Eigen::Index n = t.params.size();
  Eigen::VectorXf a(n), theta0(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    a[i] = 0.2F + 0.05F * static_cast<float>(i % 7);
    theta0[i] = (i % 3 == 0 ? -1.0F : 1.0F) * (0.5F + 0.01F * static_cast<float>(i % 11));
  }
  const float eta = 0.1F;
  const int steps = 25;
  SiConfig config;
  config.damping = 0.05;
  Si si(3.0, config);
  si.start_task({t.net, theta0});
  Eigen::VectorXf theta = theta0;
  for (int s = 0; s < steps; ++s) {
    const Eigen::VectorXf g = a.cwiseProduct(theta);
    theta -= eta * g;
    si.after_step(g, theta);
  }
  Eigen::VectorXd expected(n), end(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double r = 1.0 - static_cast<double>(eta) * a[i];
    double sum = 0.0;
    for (int s = 0; s < steps; ++s) sum += std::pow(r, 2 * s);
    expected[i] = eta * static_cast<double>(a[i]) * a[i] * theta0[i] * theta0[i] * sum;
    end[i] = theta0[i] * std::pow(r, steps);
  }
  CHECK((si.path_integral().cast<double>() - expected).cwiseAbs().maxCoeff() < 1e-5 * expected.maxCoeff());
  CHECK((theta.cast<double>() - end).cwiseAbs().maxCoeff() < 1e-5);

  Rng rng(1);
  si.end_task({t.net, theta, t.states, rng});
  const Eigen::Index policy = t.net.policy_count();
  const Eigen::VectorXd moved = (end - theta0.cast<double>()).head(policy);
  const Eigen::VectorXd omega =
      (expected.head(policy).array() / (moved.array().square() + config.damping)).cwiseMax(0.0).matrix();
  CHECK((si.importance().head(policy).cast<double>() - omega).cwiseAbs().maxCoeff() < 1e-4 * omega.maxCoeff());
  CHECK(si.importance().tail(n - policy).isZero());  // the critic is free by default
  CHECK(si.anchor() == theta);
  CHECK(si.path_integral().isZero());  // ω restarts for the next task
}

TEST_CASE("the quadratic penalty's gradient matches finite differences of λ·Σ Ω(θ − θ*)²", "[cl][gradient]") {
  const TinyNet t;
  Mas mas(7.5, MasConfig{});
  Rng rng(3);
  mas.end_task({t.net, t.params, t.states, rng});
  Eigen::VectorXf theta = t.params;
  for (Eigen::Index i = 0; i < theta.size(); ++i) theta[i] += 0.05F * static_cast<float>((i % 5) - 2);
  Eigen::VectorXf gradient = Eigen::VectorXf::Zero(theta.size());
  mas.add_gradient(theta, gradient);
  for (Eigen::Index i = 0; i < t.net.policy_count(); i += 7) {
    Eigen::VectorXf plus = theta, minus = theta;
    plus[i] += 1e-2F;
    minus[i] -= 1e-2F;
    const double numeric = (mas.penalty(plus) - mas.penalty(minus)) / 2e-2;
    INFO("parameter " << i);
    CHECK(gradient[i] == Approx(numeric).epsilon(1e-3).margin(1e-6));
  }
}

TEST_CASE("L2 anchors every regularized parameter at the latest task, L2-init at θ₀ from the start", "[cl][l2]") {
  const TinyNet t;
  Rng rng(2);
  L2 l2(2.0, L2Config{});
  CHECK(l2.penalty(t.params) == 0.0);  // nothing before the first task ends
  l2.start_task({t.net, t.params});
  l2.end_task({t.net, t.params, t.states, rng});
  const Eigen::VectorXf later = t.params + Eigen::VectorXf::Constant(t.params.size(), 0.1F);
  l2.end_task({t.net, later, t.states, rng});
  CHECK(l2.anchor() == later);
  // Two tasks seen: weight 2 on every policy parameter (l2.combine: add, Continual World's).
  CHECK(l2.importance().head(t.net.policy_count()).isConstant(2.0F));
  CHECK(l2.importance().tail(t.params.size() - t.net.policy_count()).isZero());
  CHECK(l2.penalty(t.params) == Approx(2.0 * 2 * 0.01 * static_cast<double>(t.net.policy_count())).epsilon(1e-4));

  L2InitConfig with_critic;
  with_critic.regularize_critic = true;
  L2Init init(2.0, with_critic);
  init.start_task({t.net, t.params});
  init.end_task({t.net, later, t.states, rng});
  init.start_task({t.net, later});
  CHECK(init.anchor() == t.params);                                    // never moves
  CHECK(init.importance() == Eigen::VectorXf::Ones(t.params.size()));  // critic included when asked
}

TEST_CASE("every method with a strength gives its learner's results bit for bit at λ = 0", "[cl][lambda0]") {
  const Config config = load_config(kSmoke, {"experiment.timesteps_per_task=128", "sac.update_after=16",
                                             "sac.update_every=16", "sac.start_steps=32", "sac.batch_size=16"});
  const ExperimentData data = prepare_experiment(config);
  const std::vector<std::size_t> tasks = {0, 1, 2};
  const std::string method = GENERATE(from_range(methods_with_strength()));
  INFO(method);
  // Fine-tuning on the method's own learner: ppo or sac.
  const std::string baseline = learner_name(method_info(method).learner);
  Eigen::VectorXf baseline_params;
  RunObserver keep_baseline;
  keep_baseline.task_done = [&](const TaskSnapshot& s) { baseline_params = s.agent.parameters(); };
  const RunResult plain = run_protocol(config, data, {baseline, 0, 7}, tasks, nullptr, keep_baseline);
  Eigen::VectorXf params;
  RunObserver keep;
  keep.task_done = [&](const TaskSnapshot& s) { params = s.agent.parameters(); };
  const RunSpec spec{method, 0.0, 7};
  const auto hooks = make_method_hooks(spec, config);
  REQUIRE(hooks != nullptr);
  const RunResult run = run_protocol(config, data, spec, tasks, hooks.get(), keep);
  CHECK(run.rewards == plain.rewards);
  CHECK(run.curve.size() == plain.curve.size());
  REQUIRE(params.size() == baseline_params.size());
  CHECK(std::memcmp(params.data(), baseline_params.data(), sizeof(float) * static_cast<std::size_t>(params.size())) ==
        0);
}

TEST_CASE("with a huge λ every penalty method holds its important parameters at the anchor", "[cl][anchor]") {
  const Config config = load_config(kSmoke, {"experiment.timesteps_per_task=512"});
  const ExperimentData data = prepare_experiment(config);
  const ActorCritic<float> net(4, config.network, kActionSize);
  const Eigen::Index policy = net.policy_count();
  // Max |θ − θ*| over the policy's parameters whose importance is at least 1 % of the
  // largest, through the second task (for L2-init: through the first, against θ₀).
  auto drift = [&](const std::string& method, double lambda) {
    std::vector<Eigen::VectorXf> after;
    Eigen::VectorXf initial;
    // The importance the second task trains under: what the first task's end consolidated.
    Eigen::VectorXf weight = Eigen::VectorXf::Ones(policy);
    RunObserver observer;
    observer.task_done = [&](const TaskSnapshot& s) {
      after.push_back(s.agent.parameters());
      const auto* quadratic = dynamic_cast<const QuadraticPenalty*>(s.hooks);
      if (after.size() == 1 && quadratic != nullptr) weight = quadratic->importance().head(policy);
    };
    const RunSpec spec{method, lambda, 11};
    const auto hooks = make_method_hooks(spec, config);
    const PpoAgent fresh(4, kActionSize, config.network, config.ppo, 11);
    initial = fresh.parameters();
    run_protocol(config, data, spec, {0, 3}, hooks.get(), observer);
    const bool to_init = method == "ppo_l2_init";
    const Eigen::VectorXf moved = to_init ? Eigen::VectorXf(after[0] - initial) : Eigen::VectorXf(after[1] - after[0]);
    float worst = 0.0F;
    for (Eigen::Index i = 0; i < policy; ++i) {
      if (weight[i] >= 0.01F * weight.maxCoeff()) worst = std::max(worst, std::abs(moved[i]));
    }
    return worst;
  };
  const float ppo = drift("ppo", 0.0);
  const std::string method = GENERATE(from_range(parameter_anchoring_methods()));
  const float held = drift(method, 1e7);
  INFO(method << ": max |θ − θ*| over the important policy parameters " << held << ", PPO " << ppo);
  CHECK(held < 0.01F);
  CHECK(held < 0.2F * ppo);
}

TEST_CASE("SI's state survives state() and restore(), and an unknown method is an error", "[cl][state]") {
  const TinyNet t;
  Rng rng(4);
  Si si(1.0, SiConfig{});
  si.start_task({t.net, t.params});
  si.after_step(Eigen::VectorXf::Constant(t.params.size(), 0.5F), t.params * 0.9F);
  si.end_task({t.net, t.params * 0.9F, t.states, rng});
  si.start_task({t.net, t.params * 0.9F});
  si.after_step(Eigen::VectorXf::Constant(t.params.size(), 0.25F), t.params * 0.8F);
  Si copy(1.0, SiConfig{});
  copy.restore(si.state());
  CHECK(copy.importance() == si.importance());
  CHECK(copy.anchor() == si.anchor());
  CHECK(copy.path_integral() == si.path_integral());
  CHECK(copy.penalty(t.params) == si.penalty(t.params));

  CHECK_THROWS_WITH(method_info("ppo_foo"), Catch::Contains("unknown method 'ppo_foo'"));
  CHECK_THROWS_WITH(make_method_hooks({"ppo_foo", 1.0, 1}, Config{}), Catch::Contains("unknown method 'ppo_foo'"));
}

TEST_CASE("every method's table entry builds what its kind needs, and its state survives a checkpoint's round trip",
          "[cl][state][table]") {
  const Config config = load_config(kSmoke, {"experiment.timesteps_per_task=128"});
  const MethodInfo& method = method_info(GENERATE(from_range(methods_where([](const MethodInfo&) { return true; }))));
  INFO(method.name);
  CHECK_FALSE(method.display.empty());
  CHECK_FALSE(method.meaning.empty());
  CHECK(has_strength(method.name) == (method.strength != nullptr));
  CHECK((method.kind == MethodKind::controller) == (method.controller != nullptr));
  if (method.strength != nullptr) {
    CHECK(method_strength(config, method.name) == method.strength(config));
    CHECK(method.hooks != nullptr);  // a strength of nothing would be silently plain PPO
  }
  if (method.kind != MethodKind::learner) CHECK(method.hooks == nullptr);
  const auto hooks = make_method_hooks({method.name, 1.0, 3}, config);
  CHECK((hooks != nullptr) == (method.hooks != nullptr));
  if (!hooks) return;
  // Two tasks, so every method has consolidated once and holds importance, anchors or memories.
  const ExperimentData data = prepare_experiment(config);
  const RunSpec spec{method.name, 1.0, 3};
  // What a checkpoint after the last task keeps, and the penalty then a little off the agent.
  Eigen::VectorXf moved;
  std::vector<NamedVector> state;
  double penalty = 0.0;
  RunObserver observer;
  observer.task_done = [&](const TaskSnapshot& s) {
    moved = s.agent.parameters() * 1.01F;
    state = s.hooks->state();
    penalty = s.hooks->penalty(moved);
  };
  run_protocol(config, data, spec, {0, 1}, hooks.get(), observer);
  CHECK_FALSE(state.empty());
  const auto copy = make_method_hooks(spec, config);
  copy->restore(state);
  const std::vector<NamedVector> again = copy->state();
  REQUIRE(again.size() == state.size());
  for (std::size_t i = 0; i < state.size(); ++i) {
    CHECK(again[i].name == state[i].name);
    CHECK(again[i].values == state[i].values);
    CHECK(again[i].counts == state[i].counts);
  }
  const ActorCritic<float> ppo_net(4, config.network, kActionSize);
  SacAgent sac(4, kActionSize, config.network, config.sac, 3);
  const bool on_sac = method.learner == LearnerKind::sac;
  const PolicyView& net = on_sac ? sac.policy_view() : ppo_net;
  copy->resume({net, moved, 1, 2, on_sac ? sac.transition_loss() : nullptr});  // as a resumed run does
  CHECK(copy->penalty(moved) == penalty);
}

TEST_CASE("the behaviour-cloning term's gradient matches finite differences, MSE and KL", "[cl][bc][gradient]") {
  const CloningLoss kind = GENERATE(CloningLoss::mse, CloningLoss::kl);
  INFO((kind == CloningLoss::kl ? "kl" : "mse"));
  const TinyNet t;
  // Samples: the state, then μ* and log σ* (as the memory keeps them), made up.
  const Eigen::Index targets = 2 * Eigen::Index{kActionSize};
  Eigen::MatrixXf samples(4 + targets, t.states.cols());
  samples.topRows(4) = t.states;
  for (Eigen::Index i = 0; i < samples.cols(); ++i) {
    for (Eigen::Index d = 0; d < targets; ++d) samples(4 + d, i) = 0.1F * static_cast<float>((i + d) % 5) - 0.2F;
  }
  MlpWorkspace<float> ws(t.net.actor().shape(), samples.cols());
  Eigen::MatrixXf d_mean(kActionSize, samples.cols());
  Eigen::VectorXf gradient = Eigen::VectorXf::Zero(t.params.size());
  const double lambda = 3.0;
  behaviour_cloning_loss(t.net, t.params.data(), samples, lambda, kind, ws, d_mean, gradient.data());
  // The same loss written from its definition in double precision (the double network of the
  // same shape), differenced centrally: float forward passes leave too little precision.
  const ActorCritic<double> net64(4, NetworkConfig{{5, 4}, "tanh", -0.3}, kActionSize);
  const Eigen::MatrixXd samples64 = samples.cast<double>();
  MlpWorkspace<double> ws64(net64.actor().shape(), samples.cols());
  auto loss64 = [&](const Eigen::VectorXd& p) {
    const Eigen::MatrixXd mean = net64.actor().forward(p.data(), samples64.topRows(4), ws64);
    const Eigen::VectorXd log_std = p.segment(net64.log_std_offset(), kActionSize);
    const Eigen::MatrixXd target_mean = samples64.middleRows(4, kActionSize);
    const Eigen::MatrixXd target_log_std = samples64.bottomRows(kActionSize);
    double total = 0.0;
    for (Eigen::Index b = 0; b < samples.cols(); ++b) {
      for (Eigen::Index d = 0; d < kActionSize; ++d) {
        const double s = std::exp(log_std[d]), s_star = std::exp(target_log_std(d, b));
        const double gap = mean(d, b) - target_mean(d, b);
        // KL(N(μ*, σ*²) ‖ N(μ, σ²)) = log(σ/σ*) + (σ*² + (μ* − μ)²)/(2σ²) − ½
        total += kind == CloningLoss::kl
                     ? std::log(s / s_star) + (s_star * s_star + gap * gap) / (2 * s * s) - 0.5
                     : gap * gap + (log_std[d] - target_log_std(d, b)) * (log_std[d] - target_log_std(d, b));
      }
    }
    return lambda * total / static_cast<double>(samples.cols());
  };
  const Eigen::VectorXd params64 = t.params.cast<double>();
  CHECK(
      loss64(params64) ==
      Approx(behaviour_cloning_loss(t.net, t.params.data(), samples, lambda, kind, ws, d_mean, nullptr)).epsilon(1e-5));
  for (Eigen::Index i = 0; i < t.net.policy_count(); i += 3) {
    Eigen::VectorXd plus = params64, minus = params64;
    plus[i] += 1e-6;
    minus[i] -= 1e-6;
    const double numeric = (loss64(plus) - loss64(minus)) / 2e-6;
    INFO("parameter " << i);
    CHECK(gradient[i] == Approx(numeric).epsilon(1e-3).margin(1e-6));
  }
  for (Eigen::Index d = 0; d < kActionSize; ++d) {  // the log σ entries, each
    const Eigen::Index i = t.net.log_std_offset() + d;
    Eigen::VectorXd plus = params64, minus = params64;
    plus[i] += 1e-6;
    minus[i] -= 1e-6;
    CHECK(gradient[i] == Approx((loss64(plus) - loss64(minus)) / 2e-6).epsilon(1e-3).margin(1e-6));
  }
  CHECK(gradient.tail(t.params.size() - t.net.policy_count()).isZero());  // the critic is not involved
}

TEST_CASE("A-GEM's projection never points against g_ref and leaves g alone when they agree", "[cl][agem]") {
  Rng rng(12);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXf g(40), ref(40);
    for (Eigen::Index i = 0; i < 40; ++i) {
      g[i] = static_cast<float>(rng.normal());
      ref[i] = static_cast<float>(rng.normal());
    }
    const Eigen::VectorXf original = g;
    const double dot = g.cast<double>().dot(ref.cast<double>());
    agem_project(g, ref);
    INFO("trial " << trial << ", g·g_ref " << dot);
    if (dot >= 0) {
      CHECK(g == original);
    } else {
      CHECK(g.cast<double>().dot(ref.cast<double>()) >= -1e-5 * ref.norm() * original.norm());
      const Eigen::VectorXf expected = original - static_cast<float>(dot / ref.cast<double>().squaredNorm()) * ref;
      CHECK((g - expected).cwiseAbs().maxCoeff() < 1e-6F);
    }
  }
}

TEST_CASE("A-GEM's projection stays finite when the reference gradient is of subnormal size", "[cl][agem]") {
  // What stopped ppo_agem seed 51 on the regional OTEC-World's last task: a reference gradient of
  // |g_ref| ≈ 2e-41 (its ratios clipped almost everywhere) against a gradient of order 1e-1,
  // whose scale g·g_ref / |g_ref|² ≈ 2e41 overflows a float.
  Eigen::VectorXf g(3), ref(3);
  g << 0.3F, -0.2F, 0.1F;
  ref << -1.5e-41F, 1e-41F, 0.0F;
  REQUIRE(std::fpclassify(ref[0]) == FP_SUBNORMAL);
  agem_project(g, ref);
  REQUIRE(g.allFinite());
  // The component along the reference is gone: what is left is orthogonal to it.
  const Eigen::VectorXd r = ref.cast<double>().normalized();
  CHECK(std::fabs(g.cast<double>().dot(r)) < 1e-7);
  CHECK(g[2] == 0.1F);
}

TEST_CASE("A-GEM inside PPO: the projected gradient agrees with its memory's reference gradient", "[cl][agem]") {
  const Config config = load_config(kSmoke, {"experiment.timesteps_per_task=64"});
  const ExperimentData data = prepare_experiment(config);
  PpoAgent agent(4, kActionSize, config.network, config.ppo, 5);
  Agem agem(settings<AgemConfig>(config, "agem"), config.ppo, 5);
  OtecEnv env(data.train[0], config.env);
  agem.start_task({agent.network(), agent.parameters()});
  agent.train_task(env, 64, &agem, nullptr);
  agem.end_task(
      {agent.network(), agent.parameters(), agent.buffer().observations, agent.fisher_rng(), &agent.buffer()});
  CHECK(agem.memory().size() ==
        std::min<Eigen::Index>(settings<AgemConfig>(config, "agem").memory_per_task, config.ppo.n_steps));
  agem.start_task({agent.network(), agent.parameters()});
  const int projected = test::projected_gradients(agem, agent.parameters(), 20, [&](const Eigen::VectorXf& ref) {
    CHECK(ref.tail(ref.size() - agent.network().policy_count()).isZero());  // the actor's loss alone
  });
  CHECK(projected > 0);  // random gradients point against g_ref about half the time
  CHECK(projected < 20);
}

TEST_CASE("with a huge λ behaviour cloning keeps the actor's outputs on remembered states", "[cl][bc]") {
  const Config config = load_config(kSmoke, {"experiment.timesteps_per_task=512"});
  const ExperimentData data = prepare_experiment(config);
  // Mean squared distance of μ and log σ from what the memory holds, after the second task.
  auto distance = [&](double lambda) {
    const RunSpec spec{"ppo_bc", lambda, 11};
    const auto hooks = make_method_hooks(spec, config);
    Eigen::VectorXf last;
    RunObserver observer;
    observer.task_done = [&last](const TaskSnapshot& s) { last = s.agent.parameters(); };
    run_protocol(config, data, spec, {0, 3}, hooks.get(), observer);
    const auto& bc = dynamic_cast<const BehaviourCloning&>(*hooks);
    const ActorCritic<float> net(4, config.network, kActionSize);
    // Only the first task's memory counts: the second's was stored after training on it.
    const Eigen::MatrixXf first = bc.memory().data().leftCols(bc.memory().size() / 2);
    MlpWorkspace<float> ws(net.actor().shape(), first.cols());
    Eigen::MatrixXf d_mean(kActionSize, first.cols());
    return behaviour_cloning_loss(net, last.data(), first, 1.0, CloningLoss::mse, ws, d_mean, nullptr);
  };
  const double free = distance(0.0);
  const double held = distance(1e4);
  INFO("mean squared output distance on T1's memory: λ = 0 " << free << ", λ = 1e4 " << held);
  CHECK(held < 0.1 * free);
}
