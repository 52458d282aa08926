// `otec-crl control`'s latency per row: one measured line in, its setpoint line out — the CSV
// split, the screening, the policy's forward pass and the plant model's prediction — for a
// policy of configs/<plant>.yaml's network on the open-cycle (range(0) = 0) and the
// closed-cycle plant (1). The command adds only the line read and the flushed write.
#include <benchmark/benchmark.h>

#include "core/experiment/control_session.hpp"

namespace {

using namespace otec;

void BM_ControlStep(benchmark::State& state) {
  const std::string plant = state.range(0) == 0 ? "open_cycle" : "closed_cycle";
  const Config config = load_config(std::string(OTEC_SOURCE_DIR) + "/configs/" + plant + ".yaml");
  // A policy of the config's shape with its initial weights: the work per row is the same
  // as a trained one's.
  Checkpoint checkpoint;
  checkpoint.observation_size = static_cast<int>(kFeatureCount) + (config.pipeline.features.cold_water ? 1 : 0);
  checkpoint.action_size = static_cast<int>(plant_of(config.env).action_count());
  checkpoint.network = config.network;
  checkpoint.seed = 42;
  checkpoint.regime_names = {config.pipeline.regimes.front().name};
  checkpoint.standardization = {Standardization{}};
  checkpoint.parameters =
      PpoAgent(checkpoint.observation_size, checkpoint.action_size, config.network, config.ppo, 42).parameters();
  const PolicySetpoints policy(checkpoint, config, checkpoint.regime_names.front());
  ControlSession session(policy, 1, "time,warm_c,cold_c", "bench", ReadingLimits{});
  const std::string lines[] = {"2020-01-01T00,27.5,4.4", "2020-01-01T01,27.25,4.5", "2020-01-01T02,26.75,4.6"};
  std::size_t index = 0;
  for (auto _ : state) {
    const CsvRow row = session.step(index, lines[index % 3]);
    benchmark::DoNotOptimize(row.text().data());
    ++index;
  }
  state.SetLabel(plant);
}
BENCHMARK(BM_ControlStep)->DenseRange(0, 1)->Unit(benchmark::kMicrosecond);

}  // namespace
