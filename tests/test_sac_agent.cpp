// The SAC agent as a whole: Continual World's schedule, reproducibility, a state that resumes
// mid-task to the same bytes, no allocation per env step or gradient step, and learning on the
// paper's T1 and the open-cycle plant.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>

#include "core/experiment/method_table.hpp"
#include "core/experiment/protocol.hpp"
#include "core/rl/sac_agent.hpp"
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
    c.l2.regularize_critic = critics_too;
    std::vector<Eigen::VectorXf> after;
    RunObserver observer;
    observer.task_done = [&after](const TaskSnapshot& s) { after.push_back(s.agent.parameters()); };
    const RunSpec spec{method, lambda, 3};
    const auto method_hooks = make_regularizer(spec, c);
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
