#include "app/sweep_command.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>

#include "app/checkpoint_staging.hpp"
#include "app/command.hpp"
#include "app/interrupt.hpp"
#include "app/output_directory.hpp"
#include "core/common/errors.hpp"
#include "core/experiment/checkpoint.hpp"
#include "core/experiment/continual_metrics.hpp"
#include "core/experiment/regime_report.hpp"
#include "core/experiment/results_csv.hpp"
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

// The shift schedule at known boundaries: W1 and the factor on λ after each task (the λ of
// each run is the factor times its own; consolidations.csv has them all).
void log_shift_schedule(const Config& config, const ExperimentData& data, const std::vector<std::size_t>& tasks) {
  const std::vector<double> w1 = boundary_distances(config, data, tasks);
  if (w1.empty()) return;
  double sum = 0.0;
  for (double w : w1) sum += w;
  const double mean = sum / static_cast<double>(w1.size());
  for (std::size_t j = 0; j < w1.size(); ++j) {
    spdlog::info("λ schedule shift: {} → {}: W1(ΔT̂) = {:.4f}, λ × {:.3f} while training task {}",
                 data.regimes[tasks[j]].config.name, data.regimes[tasks[j + 1]].config.name, w1[j],
                 mean > 0.0 ? w1[j] / mean : 1.0, j + 2);
  }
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

// A shell word: as is when it is plain, else in single quotes.
std::string shell_word(const std::string& word) {
  const bool plain = !word.empty() && word.find_first_not_of(
                                          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789._/=,:+-") == std::string::npos;
  if (plain) return word;
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// The command line that continues an interrupted sweep.
std::string resume_command(const SweepOptions& o, const std::filesystem::path& out) {
  std::string line =
      "otec-crl " + o.command + " " + shell_word(o.config) + " --out " + shell_word(out.string()) + " --resume";
  const std::pair<const char*, const std::string*> flags[] = {{"--methods", &o.selection.methods},
                                                              {"--lambda", &o.selection.lambdas},
                                                              {"--seeds", &o.selection.seeds},
                                                              {"--tasks", &o.tasks},
                                                              {"--shard", &o.selection.shard}};
  for (const auto& [flag, value] : flags) {
    if (!value->empty()) line += std::string(" ") + flag + " " + shell_word(*value);
  }
  for (const auto& set : o.overrides) line += " --set " + shell_word(set);
  return line;
}

// A checkpoint of this command's config, or an input error naming the file.
Checkpoint read_resume_checkpoint(const std::filesystem::path& path, const std::string& config_yaml) {
  Checkpoint c = read_checkpoint(path);
  if (c.config_yaml != config_yaml) {
    throw InputError("--resume: " + path.string() +
                     " was made with another config or other flags; resume with the same ones");
  }
  return c;
}

// Each run's latest checkpoint in `staging`, as the point it resumes from: its last task's, or
// the one within the task after it (experiment.checkpoint_every) when there is one.
std::vector<std::optional<ResumePoint>> find_resume_points(const std::filesystem::path& staging,
                                                           const std::vector<RunSpec>& specs,
                                                           const std::vector<std::size_t>& tasks,
                                                           const ExperimentData& data, const std::string& config_yaml) {
  std::vector<std::optional<ResumePoint>> points(specs.size());
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const auto run = staging / run_directory_name(specs[i]);
    int finished = -1;  // the last task position with its checkpoint
    for (std::size_t j = tasks.size(); j-- > 0;) {
      const std::size_t cycle = data.protocol.passes > 1 ? cycle_of(j, tasks.size(), data.protocol.passes) : 0;
      const auto path = run / checkpoint_file_name(data.regimes[tasks[j]].config.name, cycle);
      if (!std::filesystem::exists(path)) continue;
      points[i] = resume_point(read_resume_checkpoint(path, config_yaml), specs[i], tasks, data, path.string());
      finished = static_cast<int>(j);
      break;
    }
    const auto within = run / kWithinTaskCheckpointName;
    if (!std::filesystem::exists(within)) continue;
    const Checkpoint c = read_resume_checkpoint(within, config_yaml);
    // One left from a task that has finished since is older than that task's checkpoint.
    if (c.task_index == finished + 1) points[i] = resume_point(c, specs[i], tasks, data, within.string());
  }
  return points;
}

// Failed and interrupted runs on stderr; the exit status they call for.
int report_run_statuses(const std::vector<RunResult>& runs, const SweepOptions& options,
                        const std::filesystem::path& out, const InterruptWatcher& watcher) {
  std::size_t complete = 0, failed = 0, stopped = 0, stopped_tasks = 0;
  for (const auto& run : runs) {
    if (run.status == RunStatus::complete) ++complete;
    if (run.status == RunStatus::failed) {
      ++failed;
      spdlog::error("run failed: {}", run.error);
    }
    if (run.status == RunStatus::interrupted) {
      ++stopped;
      stopped_tasks += run.rewards.size();
    }
  }
  if (watcher.interrupted()) {
    spdlog::warn(
        "interrupted by {}: {} of {} runs complete (their rows are in {}); {} stopped with {} task(s) "
        "checkpointed. Continue with:\n  {}",
        watcher.signal_number() == SIGTERM ? "SIGTERM" : "SIGINT", complete, runs.size(), out.string(), stopped,
        stopped_tasks, resume_command(options, out));
    return 130;
  }
  if (failed > 0) {
    spdlog::error("{} of {} runs failed (marked in {}/runs.csv): the others are in the CSVs", failed, runs.size(),
                  out.string());
    return 1;
  }
  return 0;
}

// The config with the flags applied and the runs of this command line's shard.
struct SweepPlan {
  Config config;
  std::vector<RunSpec> specs;
  std::size_t matrix_size = 0;
  Shard shard;
};

SweepPlan plan_sweep(const SweepOptions& options, const ConfigAdjustment& adjust) {
  SweepPlan plan;
  plan.config = load_config(options.config, options.overrides);
  apply_run_selection(options.selection, plan.config);
  if (adjust) adjust(plan.config);
  plan.shard = options.selection.shard.empty() ? Shard{} : parse_shard(options.selection.shard);
  const auto matrix = run_matrix(plan.config);
  plan.matrix_size = matrix.size();
  plan.specs = select_shard(matrix, plan.shard);
  if (plan.specs.empty()) {
    throw InputError("--shard " + options.selection.shard + ": selects no run of the " + std::to_string(matrix.size()) +
                     " in the run matrix");
  }
  return plan;
}

}  // namespace

void add_sweep_options(CLI::App& sub, SweepOptions& options, bool with_methods) {
  sub.add_option("--out", options.out,
                 with_methods ? "output directory (default: results/<name>)"
                              : "output directory (default: results/<name>/ablation)");
  sub.add_option("--tasks", options.tasks, "regimes to train on, in order, e.g. T1,T2 (default: all)");
  sub.add_flag("--force", options.force, "overwrite the results already in --out");
  sub.add_flag("--resume", options.resume,
               "continue the runs in --out from their last checkpoints (task ends, or within a task with "
               "experiment.checkpoint_every; same config and flags)")
      ->excludes("--force");
  sub.add_flag("--list-runs", options.list_runs,
               "print the runs these flags select (with --shard, that shard's) as CSV method,lambda,seed,run "
               "and train nothing");
  add_run_selection_options(sub, options.selection, with_methods);
  add_set_option(sub, options.overrides);
}

int list_sweep_runs(const SweepOptions& options, const ConfigAdjustment& adjust) {
  std::cout << run_list_csv(plan_sweep(options, adjust).specs);
  return 0;
}

SweepOutcome run_sweep_command(const SweepOptions& options, const std::string& default_subdirectory,
                               const ConfigAdjustment& adjust) {
  namespace fs = std::filesystem;
  SweepPlan plan = plan_sweep(options, adjust);
  SweepOutcome outcome;
  outcome.config = std::move(plan.config);
  const Config& config = outcome.config;
  const std::vector<RunSpec>& specs = plan.specs;
  const Shard& shard = plan.shard;
  const std::size_t matrix_size = plan.matrix_size;
  outcome.out = options.out.empty() ? fs::path("results") / config.name / default_subdirectory : fs::path(options.out);
  const fs::path& out = outcome.out;
  const std::string config_yaml = resolved_config_yaml(config);
  if (options.resume) {
    if (!fs::exists(out / "checkpoints") && !fs::exists(out / ".checkpoints.partial")) {
      throw InputError("--resume: " + out.string() + " holds no checkpoints to resume from");
    }
    std::ifstream previous(out / "config.resolved.yaml", std::ios::binary);
    std::stringstream text;
    text << previous.rdbuf();
    if (previous && text.str() != config_yaml) {
      throw InputError("--resume: " + (out / "config.resolved.yaml").string() +
                       " differs from this command's config and flags; resume with the same ones");
    }
  }
  const OutputLock lock = prepare_output_directory(out, options.force || options.resume);

  outcome.data = prepare_experiment(config);
  const ExperimentData& data = outcome.data;
  outcome.tasks = training_order(config, task_order(data, options.tasks));
  const int threads = thread_count(options.selection);
  log_shift_schedule(config, data, outcome.tasks);

  CheckpointStaging staging(out, options.resume);
  const auto resume = options.resume ? find_resume_points(staging.directory(), specs, outcome.tasks, data, config_yaml)
                                     : std::vector<std::optional<ResumePoint>>(specs.size());
  std::size_t done_before = 0;
  for (const auto& point : resume) done_before += point ? point->history.rewards.size() : 0;
  spdlog::info(
      "{} runs x {} tasks on {} thread(s) -> {}{}{}", specs.size(), outcome.tasks.size(), threads, out.string(),
      shard.count > 1 ? " (shard " + options.selection.shard + " of " + std::to_string(matrix_size) + " runs)" : "",
      options.resume ? "; resuming, " + std::to_string(done_before) + " task(s) already done" : "");

  CheckpointWriter checkpoints(staging.directory());
  Progress progress(specs.size() * outcome.tasks.size() - done_before, data);
  InterruptWatcher watcher;
  RunObserver observer;
  observer.stop = &watcher.stop_flag();
  observer.task_progress = [&](const TaskSnapshot& t) { checkpoints.write(make_checkpoint(t, data, config_yaml)); };
  observer.task_done = [&](const TaskSnapshot& t) {
    checkpoints.write(make_checkpoint(t, data, config_yaml));
    progress.task_done(t);
  };
  const auto start = std::chrono::steady_clock::now();
  try {
    outcome.runs = run_sweep(config, data, specs, outcome.tasks, threads, observer, &resume);
    outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    write_result_files(out, config_yaml, regimes_csv(data), outcome.runs, data, config.experiment.sp_alpha);
    staging.commit();
  } catch (const RunError& e) {
    // A write that failed (a full disk, a quota, a read-only remount): what finished is kept.
    const std::size_t kept = staging.checkpoint_count();
    throw RunError(std::string(e.what()) + "; " + std::to_string(kept) + " finished task checkpoint(s) are kept in " +
                   staging.directory().string() + ": fix the cause and rerun the same command with --resume");
  }
  if (const std::string note = missing_reference_note(complete_runs(outcome.runs)); !note.empty()) {
    spdlog::info("{}", note);
  }
  outcome.exit_status = report_run_statuses(outcome.runs, options, out, watcher);
  return outcome;
}

}  // namespace otec::app
