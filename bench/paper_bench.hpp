#pragma once
// What the learner benchmarks share: the paper's config and regimes (built once), an MLP's
// FLOPs per sample, and the two counters every training benchmark reports.
#include <benchmark/benchmark.h>

#include <string>

#include "core/experiment/protocol.hpp"

namespace otec::bench {

inline const Config& paper_config() {
  static const Config config = load_config(std::string(OTEC_SOURCE_DIR) + "/configs/paper.yaml");
  return config;
}

inline const ExperimentData& paper_data() {
  static const ExperimentData data = prepare_experiment(paper_config());
  return data;
}

// FLOPs of one sample through an MLP: forward 2·Σ in·out; backward twice that (weights and inputs).
inline double mlp_flops(const MlpShape& shape, bool with_backward) {
  double forward = 0;
  for (const auto& layer : shape.layers()) forward += 2.0 * static_cast<double>(layer.in * layer.out);
  return with_backward ? 3.0 * forward : forward;
}

inline void report(benchmark::State& state, double steps, double flops) {
  state.counters["env_steps/s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  state.counters["GFLOP/s"] = benchmark::Counter(flops / 1e9, benchmark::Counter::kIsRate);
}

}  // namespace otec::bench
