// What the methods estimate importance on and remember: the reservoir sample of a whole task
// against the final rollout, the analytic Fisher against many-draw Monte Carlo, L2's combining,
// and two wirings a unit test of the methods alone would miss (SI's gradient, A-GEM's reference).
#include <catch2/catch.hpp>
#include <cmath>

#include "core/cl/agem.hpp"
#include "core/cl/ewc.hpp"
#include "core/cl/l2.hpp"
#include "core/cl/mas.hpp"
#include "core/cl/task_sample.hpp"
#include "core/experiment/sweep.hpp"

namespace {
constexpr int kActionSize = 3;  // the paper's plant: f, p, τ
}  // namespace

using namespace otec;

namespace {

const std::string kSmoke = std::string(OTEC_SOURCE_DIR) + "/configs/smoke.yaml";

// Columns 0..n-1 of one row, the value naming the column.
Eigen::MatrixXf numbered(Eigen::Index first, Eigen::Index n) {
  Eigen::MatrixXf m(1, n);
  for (Eigen::Index c = 0; c < n; ++c) m(0, c) = static_cast<float>(first + c);
  return m;
}

struct SmallNet {
  ActorCritic<float> net{4, NetworkConfig{{5, 4}, "tanh", -0.3}, kActionSize};
  Eigen::VectorXf params;
  SmallNet() {
    params.resize(net.parameter_count());
    Rng init(9);
    net.initialize(params.data(), -0.3, init);
    for (Eigen::Index i = 0; i < params.size(); ++i) params[i] += 0.3F * static_cast<float>(init.normal());
  }
};

// A rollout whose observations are all `value` (4 × steps).
RolloutBuffer constant_rollout(float value, Eigen::Index steps) {
  RolloutBuffer r(4, kActionSize, steps);
  r.observations.setConstant(value);
  return r;
}

}  // namespace

TEST_CASE("the reservoir keeps a uniform sample of every column offered since the segment began", "[cl][sample]") {
  // 40 columns in four rollouts of 10, 10 kept: each column is kept with chance 1/4, whatever
  // rollout it came in (the final rollout alone would keep columns 30-39 only).
  std::vector<int> kept(40, 0);
  const int trials = 4000;
  for (int t = 0; t < trials; ++t) {
    TaskSample sample(TaskSampleMode::reservoir, 10, static_cast<std::uint64_t>(t));
    sample.start_segment();
    for (Eigen::Index r = 0; r < 4; ++r) sample.offer(numbered(10 * r, 10));
    const Eigen::MatrixXf columns = sample.columns(numbered(30, 10));
    REQUIRE(columns.cols() == 10);
    for (Eigen::Index c = 0; c < columns.cols(); ++c) ++kept[static_cast<std::size_t>(columns(0, c))];
  }
  for (int c = 0; c < 40; ++c) {
    INFO("column " << c << " kept " << kept[static_cast<std::size_t>(c)] << " times of " << trials);
    // Binomial(4000, 1/4): mean 1000, sd 27; ±15 % is more than five sd.
    CHECK(std::abs(kept[static_cast<std::size_t>(c)] - trials / 4) < trials / 4 * 15 / 100);
  }
  // Fewer columns than the capacity: all of them, in order.
  TaskSample small(TaskSampleMode::reservoir, 10, 1);
  small.start_segment();
  small.offer(numbered(0, 6));
  CHECK(small.columns(numbered(0, 6)) == numbered(0, 6));
  // A new segment forgets the last one's columns.
  small.start_segment();
  small.offer(numbered(100, 3));
  CHECK(small.columns(numbered(100, 3)) == numbered(100, 3));
}

TEST_CASE("the final_rollout mode is the final rollout and keeps nothing", "[cl][sample]") {
  TaskSample sample(TaskSampleMode::final_rollout, 10, 1);
  sample.start_segment();
  sample.offer(numbered(0, 30));
  CHECK(sample.columns(numbered(7, 4)) == numbered(7, 4));
  CHECK(sample.state("x").empty());
}

TEST_CASE("a reservoir restored from its state continues as if never interrupted", "[cl][sample][checkpoint]") {
  TaskSample whole(TaskSampleMode::reservoir, 8, 3);
  whole.start_segment();
  whole.start_segment();  // the second segment: stream kSampleStream + 1
  whole.offer(numbered(0, 20));
  TaskSample resumed(TaskSampleMode::reservoir, 8, 3);
  resumed.restore(whole.state("m"), "m");
  CHECK(resumed.seen() == 20);
  whole.offer(numbered(20, 30));
  resumed.offer(numbered(20, 30));
  CHECK(resumed.columns(numbered(0, 1)) == whole.columns(numbered(0, 1)));
  // A damaged state names what is wrong.
  std::vector<NamedVector> state = whole.state("m");
  state[1].values.conservativeResize(3);  // the columns, cut short
  CHECK_THROWS_WITH(resumed.restore(state, "m"), Catch::Contains("task sample 'm'"));
}

TEST_CASE("EWC and MAS estimate importance on the whole task's sample, not its final rollout", "[cl][sample]") {
  const SmallNet s;
  EwcConfig analytic;
  analytic.estimate = "analytic";  // no draws: the importance is a function of the states alone
  Ewc ewc(1.0, analytic, TaskSample(TaskSampleMode::reservoir, 64, 4));
  Mas mas(1.0, MasConfig{}, TaskSample(TaskSampleMode::reservoir, 64, 4));
  Rng rng(1);
  const RolloutBuffer early = constant_rollout(-1.0F, 32), late = constant_rollout(2.0F, 32);
  for (MethodHooks* method : std::initializer_list<MethodHooks*>{&ewc, &mas}) {
    method->start_task({s.net, s.params});
    method->after_update({early.size(), &early});
    method->after_update({late.size(), &late});
    method->end_task({s.net, s.params, late.observations, rng, &late});
  }
  // Both rollouts fit the reservoir, so the sample is exactly their 64 columns.
  Eigen::MatrixXf both(4, 64);
  both << early.observations, late.observations;
  const Eigen::VectorXf fisher = analytic_fisher(s.net, s.params, both, false);
  CHECK((ewc.anchors().front().fisher - fisher).cwiseAbs().maxCoeff() <= 1e-6F * fisher.cwiseAbs().maxCoeff());
  CHECK((fisher - analytic_fisher(s.net, s.params, late.observations, false)).cwiseAbs().maxCoeff() > 1e-3F);
  const Eigen::VectorXf omega = mas_importance(s.net, s.params, both, false).head(s.net.policy_count());
  CHECK((mas.importance().head(omega.size()) - omega).cwiseAbs().maxCoeff() <= 1e-6F * omega.cwiseAbs().maxCoeff());
}

TEST_CASE("the analytic Fisher is the Monte Carlo Fisher's expectation", "[cl][ewc][fisher]") {
  const std::string distribution = GENERATE("gaussian", "tanh_gaussian");
  NetworkConfig network{{5, 4}, "tanh", -0.3};
  network.distribution = distribution;
  const ActorCritic<float> net(4, network, kActionSize);
  Eigen::VectorXf params(net.parameter_count());
  Rng init(9);
  net.initialize(params.data(), -0.3, init);
  for (Eigen::Index i = 0; i < params.size(); ++i) params[i] += 0.3F * static_cast<float>(init.normal());
  Eigen::MatrixXf states(4, 6);
  for (Eigen::Index i = 0; i < states.size(); ++i) states.data()[i] = static_cast<float>(init.normal());
  const Eigen::VectorXf exact = analytic_fisher(net, params, states, true);
  // 20,000 draws per state: the relative error of a mean-net entry is about 1 %, of a log σ
  // entry (E[(z² − 1)²] = 2, sd √56) about 2 %.
  const Eigen::Index draws = 20000;
  Eigen::MatrixXf repeated(4, states.cols() * draws);
  for (Eigen::Index k = 0; k < draws; ++k) repeated.middleCols(k * states.cols(), states.cols()) = states;
  Rng rng(5);
  const Eigen::VectorXf sampled = diagonal_fisher(net, params, repeated, rng, true);
  const float largest = exact.head(net.policy_count()).maxCoeff();
  for (Eigen::Index i = 0; i < net.policy_count(); ++i) {
    INFO(distribution << " parameter " << i << ": analytic " << exact[i] << ", Monte Carlo " << sampled[i]);
    CHECK(std::abs(sampled[i] - exact[i]) <= 0.06F * exact[i] + 1e-3F * largest);
  }
  for (int d = 0; d < kActionSize; ++d) CHECK(exact[net.log_std_offset() + d] == 2.0F);
  // The critic's part is (∂V/∂φ)², the same in both (up to float sums over 120,000 states).
  CHECK((exact.tail(params.size() - net.policy_count()) - sampled.tail(params.size() - net.policy_count()))
            .cwiseAbs()
            .maxCoeff() <= 1e-3F * exact.tail(params.size() - net.policy_count()).maxCoeff());
}

TEST_CASE("L2 adds a unit importance per task (Continual World's) or keeps 1 (replace)", "[cl][l2]") {
  const SmallNet s;
  Rng rng(1);
  const RolloutBuffer r = constant_rollout(0.0F, 4);
  for (const std::string combine : {"add", "replace"}) {
    L2Config config;
    config.combine = combine;
    L2 l2(1.0, config);
    Eigen::VectorXf theta = s.params;
    for (int task = 0; task < 3; ++task) {
      theta.array() += 0.1F;
      l2.end_task({s.net, theta, r.observations, rng, &r});
    }
    INFO(combine);
    const float expected = combine == "add" ? 3.0F : 1.0F;
    CHECK(l2.importance().head(s.net.policy_count()).isConstant(expected));
    CHECK(l2.importance().tail(s.params.size() - s.net.policy_count()).isZero());
    CHECK(l2.anchor() == theta);  // toward the latest task's parameters either way
  }
}

namespace {

// Records what PPO hands a method: the gradient add_gradient receives (PPO's own), to which it
// adds a large term as a penalty would, and the gradient after_step receives.
class GradientSpy final : public MethodHooks {
 public:
  double penalty(const Eigen::Ref<const Eigen::VectorXf>& /*parameters*/) const override { return 0.0; }
  void add_gradient(const Eigen::Ref<const Eigen::VectorXf>& /*parameters*/,
                    Eigen::Ref<Eigen::VectorXf> gradient) override {
    before.push_back(gradient);
    gradient.array() += 1.0F;
  }
  bool observes_steps() const override { return true; }
  void after_step(const Eigen::VectorXf& task_gradient, const Eigen::VectorXf& /*parameters*/) override {
    after.push_back(task_gradient);
  }
  void end_task(const TaskEnd& /*task*/) override {}
  std::vector<Eigen::VectorXf> before, after;
};

}  // namespace

TEST_CASE("SI's path integral receives PPO's own gradient, not the penalised one", "[cl][si]") {
  const Config config = load_config(kSmoke, {"experiment.timesteps_per_task=64"});
  const ExperimentData data = prepare_experiment(config);
  PpoAgent agent(4, kActionSize, config.network, config.ppo, 5);
  OtecEnv env(data.train[0], config.env);
  GradientSpy spy;
  agent.train_task(env, 64, &spy, nullptr);
  REQUIRE(!spy.after.empty());
  REQUIRE(spy.after.size() == spy.before.size());
  for (std::size_t i = 0; i < spy.after.size(); ++i) CHECK(spy.after[i] == spy.before[i]);
}

TEST_CASE("A-GEM's reference gradient is ∇ of the actor's PPO loss on the memory minibatch", "[cl][agem][gradient]") {
  const Config config = load_config(kSmoke, {"experiment.timesteps_per_task=64"});
  const ExperimentData data = prepare_experiment(config);
  PpoAgent agent(4, kActionSize, config.network, config.ppo, 5);
  Agem agem(settings<AgemConfig>(config, "agem"), config.ppo, 5);
  OtecEnv env(data.train[0], config.env);
  agem.start_task({agent.network(), agent.parameters()});
  agent.train_task(env, 64, &agem, nullptr);
  agem.end_task(
      {agent.network(), agent.parameters(), agent.buffer().observations, agent.fisher_rng(), &agent.buffer()});
  agem.start_task({agent.network(), agent.parameters()});
  Eigen::VectorXf g = Eigen::VectorXf::Zero(agent.parameters().size());
  agem.add_gradient(agent.parameters(), g);
  // The minibatch the memory drew: stream kMemoryStream + 1 (one task remembered), with replacement.
  const Eigen::MatrixXf& memory = agem.memory().data();
  Rng draws(5, kMemoryStream + 1);
  const auto batch = static_cast<Eigen::Index>(config.ppo.batch_size);
  Eigen::MatrixXd drawn(memory.rows(), batch);
  for (Eigen::Index b = 0; b < batch; ++b) {
    drawn.col(b) =
        memory.col(static_cast<Eigen::Index>(draws.below(static_cast<std::uint64_t>(memory.cols())))).cast<double>();
  }
  // The actor's loss (clipped surrogate and entropy, no value term) in double, differenced.
  const ActorCritic<double> net64(4, config.network, kActionSize);
  PpoLoss<double> loss(net64, batch);
  const Eigen::VectorXd log_probs = drawn.row(4 + kActionSize).transpose();
  const Eigen::VectorXd advantages = drawn.row(5 + kActionSize).transpose();
  const Eigen::VectorXd returns = Eigen::VectorXd::Zero(batch);
  const PpoCoefficients actor_only{config.ppo.clip_range, 0.0, config.ppo.ent_coef, true, false};
  const auto value = [&](const Eigen::VectorXd& p) {
    const PpoMinibatch<double> mb{drawn.topRows(4), drawn.middleRows(4, kActionSize), log_probs, advantages, returns};
    return loss.evaluate(p.data(), mb, actor_only, nullptr).total;
  };
  const Eigen::VectorXd params = agent.parameters().cast<double>();
  const Eigen::VectorXf& reference = agem.reference_gradient();
  REQUIRE(reference.norm() > 0);
  double dot = 0.0, norms = 0.0;
  for (Eigen::Index i = 0; i < agent.network().policy_count(); ++i) {
    Eigen::VectorXd plus = params, minus = params;
    plus[i] += 1e-6;
    minus[i] -= 1e-6;
    const double numeric = (value(plus) - value(minus)) / 2e-6;
    INFO("parameter " << i);
    CHECK(reference[i] == Approx(numeric).epsilon(2e-3).margin(1e-5));
    dot += numeric * reference[i];
    norms += numeric * numeric;
  }
  CHECK(dot > 0.99 * norms);  // the same direction, not its opposite
}

TEST_CASE("A-GEM's reference loss stays finite on transitions the policy has moved far from", "[cl][agem]") {
  const Config config = load_config(kSmoke);
  const ActorCritic<float> net(4, config.network, kActionSize);
  Eigen::VectorXf params(net.parameter_count());
  Rng init(3);
  net.initialize(params.data(), config.network.log_std_init, init);
  const Eigen::Index n = 8;
  Eigen::MatrixXf states = Eigen::MatrixXf::Random(4, n), actions = Eigen::MatrixXf::Random(kActionSize, n);
  // log π_old of −200: the ratio e^(log π + 200) overflows a float.
  const Eigen::VectorXf old_log_probs = Eigen::VectorXf::Constant(n, -200.0F);
  Eigen::VectorXf advantages(n), returns = Eigen::VectorXf::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) advantages[i] = i % 2 == 0 ? -1.0F : 0.5F;
  const PpoMinibatch<float> batch{states, actions, old_log_probs, advantages, returns};
  PpoLoss<float> loss(net, n);
  PpoCoefficients uncapped{config.ppo.clip_range, 0.0, config.ppo.ent_coef, true, false};
  PpoCoefficients capped = uncapped;
  capped.max_log_ratio = kAgemMaxLogRatio;
  Eigen::VectorXf g_uncapped = Eigen::VectorXf::Zero(params.size()), g_capped = g_uncapped;
  loss.evaluate(params.data(), batch, uncapped, g_uncapped.data());
  loss.evaluate(params.data(), batch, capped, g_capped.data());
  CHECK_FALSE(g_uncapped.allFinite());  // what stopped A-GEM's runs
  CHECK(g_capped.allFinite());
  CHECK(g_capped.norm() > 0);
}
