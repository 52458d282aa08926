// SAC speed with the paper's network (2 × 256 ReLU) and Continual World's schedule (batch 128,
// one gradient step per env step after update_after) on the real T1 regime, one thread.
// Reports env steps per second and achieved GFLOP/s.
#include <benchmark/benchmark.h>

#include "bench/paper_bench.hpp"
#include "core/experiment/protocol.hpp"
#include "core/rl/sac_agent.hpp"

namespace {

using namespace otec;
using namespace otec::bench;

constexpr int kActionSize = 3;  // the paper's plant: f, p, τ

// One gradient step per sample: the actor forward on s and s′ and backward (weights and inputs:
// two forwards' worth), so 4 forwards; the critics six forwards (Q₁, Q₂ on the stored and the
// sampled actions, the two targets), two backward passes to the weights and inputs, two to the
// inputs alone: 12.
double gradient_step_flops(const SacAgent& agent) {
  const auto& net = agent.network();
  return static_cast<double>(agent.config().batch_size) *
         (4.0 * mlp_flops(net.actor().shape(), false) + 12.0 * mlp_flops(net.critic().shape(), false));
}

// One gradient step on a minibatch of a filled buffer — the hot loop.
void BM_SacGradientStep(benchmark::State& state) {
  const Config& config = paper_config();
  SacAgent agent(4, kActionSize, config.network, config.sac, 42);
  OtecEnv env(paper_data().train[0], config.env);
  agent.train_task(env, config.sac.update_after, nullptr, {});  // a buffer to draw from
  SacUpdateStats stats;
  double steps = 0;
  for (auto _ : state) {
    agent.gradient_step(nullptr, stats);
    steps += 1;
  }
  report(state, steps, steps * gradient_step_flops(agent));
}
BENCHMARK(BM_SacGradientStep)->Unit(benchmark::kMicrosecond);

// A whole task of 10,000 env steps as the protocol runs it (the first 10,000 actions uniform, a
// gradient step per env step from step 1000 on): what `otec-crl train --methods sac` spends.
void BM_SacTask(benchmark::State& state) {
  const Config& config = paper_config();
  constexpr long kSteps = 10000;
  double steps = 0, flops = 0;
  for (auto _ : state) {
    SacAgent agent(4, kActionSize, config.network, config.sac, 42);
    OtecEnv env(paper_data().train[0], config.env);
    long gradient_steps = 0;
    agent.train_task(env, kSteps, nullptr, [&](long) { gradient_steps += agent.last_update().gradient_steps; });
    steps += kSteps;
    flops += static_cast<double>(gradient_steps) * gradient_step_flops(agent);
  }
  report(state, steps, flops);
}
BENCHMARK(BM_SacTask)->Unit(benchmark::kMillisecond);

}  // namespace
