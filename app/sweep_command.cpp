#include "app/sweep_command.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <mutex>

#include "app/command.hpp"
#include "app/output_directory.hpp"
#include "core/common/errors.hpp"
#include "core/experiment/checkpoint.hpp"
#include "core/experiment/regime_report.hpp"
#include "core/experiment/results_io.hpp"
#include "core/experiment/sweep.hpp"

namespace otec::app {
namespace {

std::vector<std::size_t> task_order(const ExperimentData& data, const std::string& tasks) {
  std::vector<std::size_t> order;
  if (tasks.empty()) {
    for (std::size_t k = 0; k < data.regimes.size(); ++k) order.push_back(k);
    return order;
  }
  for (const auto& name : split_list(tasks)) {
    try {
      order.push_back(data.index_of(name));
    } catch (const InputError& e) {
      throw InputError(std::string("--tasks: ") + e.what());
    }
  }
  return order;
}

// One line per finished task per run, with elapsed time and an ETA.
class Progress {
 public:
  Progress(std::size_t total_tasks, const ExperimentData& data) : total_(total_tasks), data_(data) {}
  void task_done(const TaskSnapshot& t) {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta = elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_);
    const std::size_t k = data_.index_of(t.regime);
    spdlog::info("[{}/{}] {}: {} trained ({} steps), R({}) = {:.4f} (oracle {:.4f}); {:.1f} s elapsed, ETA {:.1f} s",
                 done_, total_, t.spec.label(), t.regime, t.steps, t.regime, t.rewards[k], data_.oracle_eval[k],
                 elapsed, eta);
  }

 private:
  std::mutex mutex_;
  std::size_t total_, done_ = 0;
  const ExperimentData& data_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace

void add_sweep_options(CLI::App& sub, SweepOptions& options, bool with_methods) {
  sub.add_option("--out", options.out,
                 with_methods ? "output directory (default: results/<name>)"
                              : "output directory (default: results/<name>/ablation)");
  sub.add_option("--tasks", options.tasks, "regimes to train on, in order, e.g. T1,T2 (default: all)");
  sub.add_flag("--force", options.force, "overwrite the results already in --out");
  add_run_selection_options(sub, options.selection, with_methods);
  add_set_option(sub, options.overrides);
}

SweepOutcome run_sweep_command(const SweepOptions& options, const std::string& default_subdirectory,
                               const std::function<void(Config&)>& adjust) {
  SweepOutcome outcome;
  Config& config = outcome.config;
  config = load_config(options.config, options.overrides);
  apply_run_selection(options.selection, config);
  if (adjust) adjust(config);
  const Shard shard = options.selection.shard.empty() ? Shard{} : parse_shard(options.selection.shard);
  const auto matrix = run_matrix(config.experiment.methods, config.experiment.lambda, config.experiment.seeds);
  const auto specs = select_shard(matrix, shard);
  if (specs.empty()) {
    throw InputError("--shard " + options.selection.shard + ": selects no run of the " + std::to_string(matrix.size()) +
                     " in the run matrix");
  }
  outcome.out = options.out.empty() ? std::filesystem::path("results") / config.name / default_subdirectory
                                    : std::filesystem::path(options.out);
  prepare_output_directory(outcome.out, options.force);

  outcome.data = prepare_experiment(config);
  const ExperimentData& data = outcome.data;
  outcome.tasks = task_order(data, options.tasks);
  const int threads = thread_count(options.selection);
  spdlog::info(
      "{} runs x {} tasks on {} thread(s) -> {}{}", specs.size(), outcome.tasks.size(), threads, outcome.out.string(),
      shard.count > 1 ? " (shard " + options.selection.shard + " of " + std::to_string(matrix.size()) + " runs)" : "");

  const std::string config_yaml = resolved_config_yaml(config);
  CheckpointWriter checkpoints(outcome.out / "checkpoints");
  Progress progress(specs.size() * outcome.tasks.size(), data);
  RunObserver observer;
  observer.task_done = [&](const TaskSnapshot& t) {
    checkpoints.write(make_checkpoint(t, data, config_yaml));
    progress.task_done(t);
  };
  const auto start = std::chrono::steady_clock::now();
  outcome.runs = run_sweep(config, data, specs, outcome.tasks, threads, observer);
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_result_files(outcome.out, config_yaml, regimes_csv(data), outcome.runs, data, config.experiment.sp_alpha);
  return outcome;
}

}  // namespace otec::app
