// PPO speed with the paper's defaults (2 × 256 ReLU, n_steps 256, 10 epochs, batch 64) on
// the real T1 regime, one thread. Reports env steps per second and achieved GFLOP/s.
#include <benchmark/benchmark.h>

#include "bench/paper_bench.hpp"
#include "core/cl/ewc.hpp"
#include "core/experiment/protocol.hpp"

namespace {
constexpr int kActionSize = 3;  // the paper's plant: f, p, τ
}  // namespace

namespace {

using namespace otec;
using namespace otec::bench;

double update_flops_per_step(const PpoAgent& agent) {
  const auto& net = agent.network();
  return agent.config().n_epochs * (mlp_flops(net.actor().shape(), true) + mlp_flops(net.critic().shape(), true));
}

// One PPO update (10 epochs over a 256-step rollout) — the hot loop.
void BM_PpoUpdate(benchmark::State& state) {
  const Config& config = paper_config();
  PpoAgent agent(4, kActionSize, config.network, config.ppo, 42);
  OtecEnv env(paper_data().train[0], config.env);
  agent.start_task(env);
  agent.collect_rollout(env);
  for (auto _ : state) {
    const UpdateStats stats = agent.update(nullptr);
    benchmark::DoNotOptimize(stats.last.total);
  }
  const double steps = static_cast<double>(state.iterations()) * config.ppo.n_steps;
  report(state, steps, steps * update_flops_per_step(agent));
}
BENCHMARK(BM_PpoUpdate)->Unit(benchmark::kMillisecond);

// One rollout of 256 env steps (actor and critic forward per step, sampling, env).
void BM_PpoRollout(benchmark::State& state) {
  const Config& config = paper_config();
  PpoAgent agent(4, kActionSize, config.network, config.ppo, 42);
  OtecEnv env(paper_data().train[0], config.env);
  agent.start_task(env);
  for (auto _ : state) agent.collect_rollout(env);
  const auto& net = agent.network();
  const double per_step = mlp_flops(net.actor().shape(), false) + mlp_flops(net.critic().shape(), false);
  const double steps = static_cast<double>(state.iterations()) * config.ppo.n_steps;
  report(state, steps, steps * per_step);
}
BENCHMARK(BM_PpoRollout)->Unit(benchmark::kMillisecond);

// A whole task as the protocol runs it: ≥ 3000 steps = 12 rollouts + 12 updates on T1.
void BM_PpoTask(benchmark::State& state) {
  const Config& config = paper_config();
  double steps = 0, flops = 0;
  for (auto _ : state) {
    PpoAgent agent(4, kActionSize, config.network, config.ppo, 42);
    OtecEnv env(paper_data().train[0], config.env);
    long done = 0;
    agent.train_task(env, config.experiment.timesteps_per_task, nullptr, [&done](long n) { done = n; });
    steps += static_cast<double>(done);
    flops += static_cast<double>(done) * update_flops_per_step(agent);
  }
  report(state, steps, flops);
}
BENCHMARK(BM_PpoTask)->Unit(benchmark::kMillisecond);

// The second task (T2 after T1) as the protocol runs it, with `range(0)` = 0 for PPO and 1
// for PPO+EWC (λ = 5000: penalty and its gradient in every minibatch, the Fisher at the
// task's end). The ratio of the two is EWC's overhead.
void BM_SecondTask(benchmark::State& state) {
  const Config& config = paper_config();
  const bool with_ewc = state.range(0) == 1;
  PpoAgent first(4, kActionSize, config.network, config.ppo, 42);
  OtecEnv t1(paper_data().train[0], config.env);
  first.train_task(t1, config.experiment.timesteps_per_task, nullptr, [](long) {});
  Ewc ewc(5000.0, settings<EwcConfig>(config, "ewc"));
  ewc.end_task({first.network(), first.parameters(), first.buffer().observations, first.fisher_rng()});
  double steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    PpoAgent agent = first;
    Ewc hooks = ewc;
    OtecEnv env(paper_data().train[1], config.env);
    state.ResumeTiming();
    long done = 0;
    agent.train_task(env, config.experiment.timesteps_per_task, with_ewc ? &hooks : nullptr,
                     [&done](long n) { done = n; });
    if (with_ewc)
      hooks.end_task({agent.network(), agent.parameters(), agent.buffer().observations, agent.fisher_rng()});
    steps += static_cast<double>(done);
  }
  state.SetLabel(with_ewc ? "ppo_ewc" : "ppo");
  state.counters["env_steps/s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SecondTask)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// One env step alone, range(0) = 0 OtecEnv, 1 the protocols' stream abrupt (sequential,
// cyclic), 2 the stream within a gradual transition (a draw per step): what the stream adds
// to the step that a rollout's network forward passes dwarf.
void BM_EnvStep(benchmark::State& state) {
  const Config& config = paper_config();
  const ExperimentData& data = paper_data();
  const float action[3] = {0.3F, -0.2F, 0.6F};
  double sum = 0;
  if (state.range(0) == 0) {
    OtecEnv env(data.train[0], config.env);
    env.reset();
    for (auto _ : state) {
      const StepResult r = env.step(action);
      if (r.truncated) env.reset();
      sum += r.reward;
    }
  } else {
    const long transition = state.range(0) == 2 ? 1L << 40 : 0;  // the whole run inside the ramp
    RegimeStream stream(data.train, config.env, {{0, 1}, 1L << 41, transition}, Rng(42, kMixingStream));
    stream.begin_task(0);
    stream.reset();
    for (auto _ : state) {
      const StepResult r = stream.step(action);
      if (r.truncated) stream.reset();
      sum += r.reward;
      if (stream.log().size() >= 256) stream.clear_log();  // as a rollout's end does
    }
  }
  benchmark::DoNotOptimize(sum);
  const char* const names[] = {"OtecEnv", "stream, abrupt", "stream, gradual"};
  state.SetLabel(names[state.range(0)]);
}
BENCHMARK(BM_EnvStep)->DenseRange(0, 2);

// A whole PPO+EWC run (λ = 5000) over T1→T4 as run_protocol trains it, under range(0) = 0 the
// sequential protocol, 1 gradual (1024-step transitions), 2 cyclic (2 cycles: twice the steps),
// 3 detected boundaries with the shift schedule: the env steps per second say what a protocol
// costs per step (the stream's draws, the online sums, the detector), beside the training.
void BM_ProtocolRun(benchmark::State& state) {
  Config config = paper_config();
  const char* const names[] = {"sequential", "gradual", "cyclic", "detected+shift"};
  switch (state.range(0)) {
    case 1:
      config.experiment.protocol = "gradual";
      break;
    case 2:
      config.experiment.protocol = "cyclic";
      config.experiment.cycles = 2;
      break;
    case 3:
      config.cl.consolidate = "detected";
      config.cl.lambda_schedule = "shift";
      break;
    default:
      break;
  }
  const ExperimentData data = prepare_experiment(config);
  const std::vector<std::size_t> tasks = training_order(config, {0, 1, 2, 3});
  const RunSpec spec{"ppo_ewc", 5000.0, 42};
  double steps = 0;
  for (auto _ : state) {
    Ewc hooks(spec.lambda, settings<EwcConfig>(config, "ewc"));
    const RunResult run = run_protocol(config, data, spec, tasks, &hooks, {});
    if (!run.complete()) state.SkipWithError(run.error.c_str());
    steps += static_cast<double>(run.run_steps);
  }
  state.SetLabel(names[state.range(0)]);
  state.counters["env_steps/s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ProtocolRun)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
