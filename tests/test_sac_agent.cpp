// The SAC agent as a whole: Continual World's schedule, reproducibility, a state that resumes
// mid-task to the same bytes, no allocation per env step or gradient step, and learning on the
// paper's T1 and the open-cycle plant.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>

#include "core/cl/agem_sac.hpp"
#include "core/cl/ewc.hpp"
#include "core/cl/l2.hpp"
#include "core/cl/quadratic_penalty.hpp"
#include "core/experiment/method_table.hpp"
#include "core/experiment/protocol.hpp"
#include "core/rl/sac_agent.hpp"
#include "tests/agem_check.hpp"
#include "tests/malloc_counter.hpp"

using namespace otec;

namespace {

const std::string kSource = OTEC_SOURCE_DIR;
constexpr int kActionSize = 3;  // the paper's plant: f, p, τ

// The smoke config's network with SAC's schedule shrunk to the smoke config's steps.
Config small_sac_config() {
  return load_config(
      kSource + "/configs/smoke.yaml",
      {"sac.start_steps=20", "sac.update_after=10", "sac.update_every=5", "sac.batch_size=8", "sac.buffer_size=100"});
}

bool same_bytes(const Eigen::VectorXf& a, const Eigen::VectorXf& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(float) * static_cast<std::size_t>(a.size())) == 0;
}

}  // namespace

TEST_CASE("SAC follows Continual World's schedule: exploration, then update_every steps per block", "[rl][sac]") {
  const Config config = small_sac_config();
  const ExperimentData data = prepare_experiment(config);
  SacAgent agent(4, kActionSize, config.network, config.sac, 7);
  OtecEnv env(data.train[0], config.env);
  std::vector<int> gradient_steps;
  std::vector<long> progress;
  std::vector<double> q_losses;
  agent.train_task(env, 23, nullptr, [&](long done) {
    progress.push_back(done);
    gradient_steps.push_back(agent.last_update().gradient_steps);
    q_losses.push_back(agent.update_quantities(0.0)[0]);
  });
  // Blocks of 5 env steps, the last one short; updates after the steps at t = 10, 15, 20 (5 each).
  CHECK(progress == std::vector<long>{5, 10, 15, 20, 23});
  CHECK(gradient_steps == std::vector<int>{0, 0, 5, 5, 5});
  CHECK(agent.task_steps() == 23);
  CHECK(agent.replay().size() == 23);
  // A block without a gradient step reports no losses (blank in train_stats.csv).
  CHECK(std::isnan(q_losses[1]));
  CHECK(std::isfinite(q_losses[2]));
  // A new task empties the buffer (sac.replay: reset) and restarts the task's count.
  agent.start_task(env);
  CHECK(agent.replay().size() == 0);
  CHECK(agent.task_steps() == 0);
}

TEST_CASE("a SAC run is bit-reproducible from its seed, and another seed differs", "[rl][sac][determinism]") {
  const Config config = small_sac_config();
  const ExperimentData data = prepare_experiment(config);
  auto train = [&](int seed) {
    SacAgent agent(4, kActionSize, config.network, config.sac, static_cast<std::uint64_t>(seed));
    for (std::size_t task = 0; task < 2; ++task) {
      OtecEnv env(data.train[task], config.env);
      agent.train_task(env, 60, nullptr, {});
    }
    return agent.parameters();
  };
  const Eigen::VectorXf a = train(1), b = train(1), c = train(2);
  CHECK(same_bytes(a, b));
  CHECK(a != c);
}

TEST_CASE("SAC's state resumes a task mid-way to the same bytes", "[rl][sac][checkpoint]") {
  const Config config = small_sac_config();
  const ExperimentData data = prepare_experiment(config);
  OtecEnv env(data.train[0], config.env);
  SacAgent whole(4, kActionSize, config.network, config.sac, 3);
  whole.train_task(env, 40, nullptr, {});
  // A second agent picks up from the first's parameters and state() after 40 steps; both go on.
  SacAgent resumed(4, kActionSize, config.network, config.sac,
                   99);  // another seed: everything must come from the state
  resumed.parameters() = whole.parameters();
  resumed.restore(whole.state());
  OtecEnv env2(data.train[0], config.env);
  env2.seek(env.position());
  resumed.set_cursor({env2.seek(env.position()), false});
  whole.train_task(env, 30, nullptr, {}, false);
  resumed.train_task(env2, 30, nullptr, {}, false);
  CHECK(whole.task_steps() == 70);
  CHECK(same_bytes(whole.parameters(), resumed.parameters()));
  CHECK(same_bytes(whole.target_parameters(), resumed.target_parameters()));
  CHECK(whole.log_alpha() == resumed.log_alpha());
  // The state names are the ones checkpoints read.
  const LearnerState state = whole.state();
  const LearnerStateNames names = learner_state_names(LearnerKind::sac);
  REQUIRE(state.vectors.size() == names.vectors.size());
  for (std::size_t i = 0; i < names.vectors.size(); ++i) CHECK(state.vectors[i].first == names.vectors[i]);
  for (std::size_t i = 0; i < names.integers.size(); ++i) CHECK(state.integers[i].first == names.integers[i]);
  for (std::size_t i = 0; i < names.generators.size(); ++i) CHECK(state.generators[i].first == names.generators[i]);
  CHECK_THROWS_AS(SacAgent(5, kActionSize, config.network, config.sac, 1).restore(state), std::invalid_argument);
}

TEST_CASE("SAC's env steps and gradient steps do not allocate", "[rl][sac][performance]") {
  const Config config = load_config(kSource + "/configs/paper.yaml", {"sac.update_after=64", "sac.update_every=64"});
  const ExperimentData data = prepare_experiment(config);
  SacAgent agent(4, kActionSize, config.network, config.sac, 42);  // the paper's 2 × 256 network, batch 128
  OtecEnv env(data.train[0], config.env);
  agent.train_task(env, 128, nullptr, {});  // fills the buffer, one block of updates
  Eigen::internal::set_is_malloc_allowed(false);
  std::size_t allocations = 0;
  {
    const otec::test::CountMallocs count;
    agent.train_task(env, 64, nullptr, {}, false);  // 64 env steps and 64 gradient steps
    allocations = count.count();
  }
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK(agent.last_update().gradient_steps == 64);
  CHECK(allocations == 0);
}

TEST_CASE("SAC reaches 0.9 x the oracle on the paper's T1 with 8000 steps (seed 42)", "[rl][sac][learning]") {
  const Config config = load_config(kSource + "/configs/paper.yaml", {"experiment.timesteps_per_task=8000"});
  const ExperimentData data = prepare_experiment(config);
  const RunResult run = run_protocol(config, data, {"sac", 0, 42}, {0}, nullptr, {});
  REQUIRE(run.complete());
  INFO("reward " << run.rewards[0][0] << " oracle " << data.oracle_eval[0]);
  CHECK(run.rewards[0][0] >= 0.9 * data.oracle_eval[0]);
}

TEST_CASE("SAC runs the open-cycle plant at 90 % of its optimum with 7000 steps (seed 42)", "[rl][sac][learning]") {
  // γ = 0 as configs/open_cycle.yaml gives PPO: each sample is scored alone.
  const Config config =
      load_config(kSource + "/configs/open_cycle.yaml", {"experiment.timesteps_per_task=7000", "sac.gamma=0"});
  const ExperimentData data = prepare_experiment(config);
  const RunResult run = run_protocol(config, data, {"sac", 0, 42}, {0}, nullptr, {});
  REQUIRE(run.complete());
  const double net_kw = run.plant[0][0][0];  // the plant's first quantity: net kW on T1's eval split
  INFO("net kW " << net_kw << " optimum " << data.oracle_net_kw[0]);
  CHECK(net_kw >= 0.9 * data.oracle_net_kw[0]);
}

TEST_CASE("on SAC, L2 holds the actor at its anchor and leaves the critics free unless told", "[rl][sac][cl]") {
  const Config config = small_sac_config();
  const ExperimentData data = prepare_experiment(config);
  const SacNetwork<float> net(4, config.network, kActionSize);
  // How far the actor and the critics move over the second task, at strength λ.
  const auto drift = [&](const std::string& method, double lambda, bool critics_too) {
    Config c = config;
    settings<L2Config>(c, "l2").regularize_critic = critics_too;
    std::vector<Eigen::VectorXf> after;
    RunObserver observer;
    observer.task_done = [&after](const TaskSnapshot& s) { after.push_back(s.agent.parameters()); };
    const RunSpec spec{method, lambda, 3};
    const auto method_hooks = make_method_hooks(spec, c);
    const RunResult run = run_protocol(c, data, spec, {0, 1}, method_hooks.get(), observer);
    REQUIRE(run.complete());
    REQUIRE(after.size() == 2);
    const Eigen::VectorXf moved = (after[1] - after[0]).cwiseAbs();
    return std::pair{moved.head(net.actor_count()).maxCoeff(), moved.tail(2 * net.critic_count()).maxCoeff()};
  };
  const auto [free_actor, free_critics] = drift("sac", 0.0, false);
  const auto [held_actor, critics] = drift("sac_l2", 1e6, false);
  const auto [all_actor, held_critics] = drift("sac_l2", 1e6, true);
  INFO("free " << free_actor << " " << free_critics << ", held " << held_actor << " " << critics << ", all "
               << all_actor << " " << held_critics);
  CHECK(held_actor < 0.2 * free_actor);
  CHECK(critics > 0.5 * free_critics);  // Continual World's default: the actor alone
  CHECK(held_critics < 0.2 * free_critics);
}

TEST_CASE("on SAC, every penalty method holds the actor's important parameters at its anchor", "[rl][sac][cl]") {
  const Config config = small_sac_config();
  const ExperimentData data = prepare_experiment(config);
  const SacNetwork<float> net(4, config.network, kActionSize);
  const Eigen::Index actor = net.actor_count();
  // Max |θ − θ*| over the actor's parameters whose penalty curvature λ·Ω is at least 10⁴ (SI's Ω
  // on a run this short is small in absolute terms), over the second task (L2-init: over both,
  // against θ₀); and how many such parameters there are.
  const auto drift = [&](const std::string& method, double lambda) {
    std::vector<Eigen::VectorXf> after;
    // The importance the second task trains under: what the first task's end consolidated.
    Eigen::VectorXf weight = Eigen::VectorXf::Ones(actor);
    RunObserver observer;
    observer.task_done = [&](const TaskSnapshot& s) {
      after.push_back(s.agent.parameters());
      if (after.size() > 1) return;
      if (const auto* quadratic = dynamic_cast<const QuadraticPenalty*>(s.hooks)) {
        weight = quadratic->importance().head(actor);
      } else if (const auto* ewc = dynamic_cast<const Ewc*>(s.hooks)) {
        weight = ewc->anchors().front().fisher.head(actor);
      }
    };
    const RunSpec spec{method, lambda, 3};
    const auto hooks = make_method_hooks(spec, config);
    const RunResult run = run_protocol(config, data, spec, {0, 1}, hooks.get(), observer);
    REQUIRE(run.complete());
    const SacAgent fresh(4, kActionSize, config.network, config.sac, 3);
    const Eigen::VectorXf moved =
        method == "sac_l2_init" ? Eigen::VectorXf(after[1] - fresh.parameters()) : Eigen::VectorXf(after[1] - after[0]);
    float worst = 0.0F;
    int held = 0;
    for (Eigen::Index i = 0; i < actor; ++i) {
      if (lambda == 0.0 || lambda * weight[i] >= 1e4) {
        worst = std::max(worst, std::abs(moved[i]));
        ++held;
      }
    }
    return std::pair{worst, held};
  };
  std::vector<std::string> methods;
  for (const MethodInfo& m : known_methods()) {
    if (m.learner == LearnerKind::sac && m.strength != nullptr && m.section != "bc") methods.push_back(m.name);
  }
  const std::string method = GENERATE_COPY(from_range(methods));
  const auto [free, all] = drift("sac", 0.0);
  const auto [held, count] = drift(method, 1e9);
  INFO(method << ": max |θ − θ*| over " << count << " of " << all << " actor parameters " << held << ", SAC " << free);
  CHECK(free > 0.0F);
  CHECK(count >= all / 10);
  CHECK(held < 0.2F * free);
}

TEST_CASE("A-GEM on SAC: its reference is SAC's loss gradient on remembered transitions, g projected against it",
          "[rl][sac][cl][agem]") {
  const Config config = small_sac_config();
  const ExperimentData data = prepare_experiment(config);
  SacAgent agent(4, kActionSize, config.network, config.sac, 5);
  SacAgem agem(settings<AgemConfig>(config, "agem"), config.sac.batch_size, 5);
  OtecEnv env(data.train[0], config.env);
  agem.start_task({agent.policy_view(), agent.parameters(), 0, 2, agent.transition_loss()});
  agent.train_task(env, 60, &agem, nullptr);
  static const Eigen::MatrixXf kNoStates;
  agem.end_task({agent.policy_view(), agent.parameters(), kNoStates, agent.method_rng(), nullptr, &agent.replay()});
  CHECK(agem.memory().size() == settings<AgemConfig>(config, "agem").memory_per_task);
  CHECK(agem.memory().data().rows() == 2 * 4 + kActionSize + 2);  // s, a, r, s′, terminal
  agem.start_task({agent.policy_view(), agent.parameters(), 1, 2, agent.transition_loss()});
  const int projected = test::projected_gradients(agem, agent.parameters(), 20, [&](const Eigen::VectorXf& ref) {
    // Continual World's: the actor's and both critics' gradients.
    CHECK(ref.head(agent.network().actor_count()).norm() > 0.0F);
    CHECK(ref.tail(2 * agent.network().critic_count()).norm() > 0.0F);
  });
  CHECK(projected > 0);  // random gradients point against g_ref about half the time
  CHECK(projected < 20);

  // The reference is SAC's own L_Q + L_π gradient: the same loss on the same transitions and noise.
  Rng rng(8);
  Rng noise_before = agent.noise_rng();
  TransitionBatch batch(4, kActionSize, 3);
  agent.replay().sample(rng, batch);
  Eigen::VectorXf via_agent = Eigen::VectorXf::Zero(agent.parameters().size());
  agent.gradient(agent.parameters().data(), batch, via_agent);
  Eigen::MatrixXf noise(kActionSize, 3), next_noise(kActionSize, 3);
  for (Eigen::Index i = 0; i < noise.size(); ++i) noise.data()[i] = static_cast<float>(noise_before.normal());
  for (Eigen::Index i = 0; i < next_noise.size(); ++i) next_noise.data()[i] = static_cast<float>(noise_before.normal());
  SacLoss<float> loss(agent.network(), 3);
  Eigen::VectorXf direct = Eigen::VectorXf::Zero(agent.parameters().size());
  loss.evaluate(
      agent.parameters().data(), agent.target_parameters().data(), agent.log_alpha(),
      {batch.observations, batch.actions, batch.rewards, batch.next_observations, batch.terminals, noise, next_noise},
      {config.sac.gamma, config.sac.target_entropy * kActionSize}, direct.data());
  CHECK(same_bytes(via_agent, direct));
}
