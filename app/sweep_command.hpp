#pragma once
// What `train` and `ablate` share: load the config, build the regimes, run the (sharded)
// run matrix on the thread pool with progress lines and checkpoints, write the CSVs.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "app/run_options.hpp"
#include "core/experiment/protocol.hpp"

namespace otec::app {

struct SweepOptions {
  std::string command;  // "train" or "ablate", for messages
  std::string config;
  std::string out;  // empty: results/<name>, plus `default_subdirectory`
  std::string tasks;
  bool force = false;
  bool resume = false;  // continue the runs in --out from their last task checkpoints
  RunSelection selection;
  std::vector<std::string> overrides;
};

struct SweepOutcome {
  Config config;
  ExperimentData data;
  std::vector<std::size_t> tasks;
  std::vector<RunResult> runs;
  std::filesystem::path out;
  double seconds = 0.0;
  int exit_status = 0;  // 0 all complete, 1 a run failed, 130 interrupted
};

// Registers --out, --tasks, --force, the run selection and --set on `sub`.
void add_sweep_options(CLI::App& sub, SweepOptions& options, bool with_methods);

// `adjust` sets what the command fixes (ablate: methods and λ) after the flags are applied.
// Failed and interrupted runs are reported on stderr; the caller prints its table and returns
// exit_status.
SweepOutcome run_sweep_command(const SweepOptions& options, const std::string& default_subdirectory,
                               const std::function<void(Config&)>& adjust);

}  // namespace otec::app
