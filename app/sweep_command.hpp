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
  bool resume = false;     // continue the runs in --out from their last checkpoints
  bool list_runs = false;  // print the (sharded) run matrix as CSV and run nothing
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

// What the command fixes (ablate: methods and λ), applied after the flags.
using ConfigAdjustment = std::function<void(Config&)>;

// Failed and interrupted runs are reported on stderr; the caller prints its table and returns
// exit_status.
SweepOutcome run_sweep_command(const SweepOptions& options, const std::string& default_subdirectory,
                               const ConfigAdjustment& adjust);

// --list-runs: the runs this command line would train (its shard's, with --shard) as CSV on
// stdout, `method,lambda,seed,run` (run: the checkpoint folder); reads no data. Returns 0.
int list_sweep_runs(const SweepOptions& options, const ConfigAdjustment& adjust);

}  // namespace otec::app
