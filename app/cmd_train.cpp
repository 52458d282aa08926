// `otec-crl train`: the run matrix (methods × λ × seeds) trained sequentially over the
// regimes, in parallel; writes the CSVs, checkpoints and the Table IV analogue.
#include <spdlog/spdlog.h>

#include <chrono>
#include <iostream>
#include <mutex>

#include "app/command.hpp"
#include "app/output_directory.hpp"
#include "app/run_options.hpp"
#include "core/common/atomic_file.hpp"
#include "core/common/errors.hpp"
#include "core/common/format.hpp"
#include "core/experiment/checkpoint.hpp"
#include "core/experiment/regime_report.hpp"
#include "core/experiment/results_csv.hpp"
#include "core/experiment/sweep.hpp"

namespace otec::app {
namespace {

struct TrainOptions {
  std::string config;
  std::string out;
  std::string tasks;
  bool force = false;
  RunSelection selection;
  std::vector<std::string> overrides;
};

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

int run_train(const TrainOptions& options) {
  Config config = load_config(options.config, options.overrides);
  apply_run_selection(options.selection, config);
  const std::filesystem::path out =
      options.out.empty() ? std::filesystem::path("results") / config.name : std::filesystem::path(options.out);
  prepare_output_directory(out, options.force);

  const ExperimentData data = prepare_experiment(config);
  const std::vector<std::size_t> tasks = task_order(data, options.tasks);
  const auto specs = run_matrix(config.experiment.methods, config.experiment.lambda, config.experiment.seeds);
  const int threads = thread_count(options.selection);
  spdlog::info("{} runs x {} tasks on {} thread(s) -> {}", specs.size(), tasks.size(), threads, out.string());

  const std::string config_yaml = resolved_config_yaml(config);
  CheckpointWriter checkpoints(out / "checkpoints");
  Progress progress(specs.size() * tasks.size(), data);
  RunObserver observer;
  observer.task_done = [&](const TaskSnapshot& t) {
    checkpoints.write(make_checkpoint(t, data, config_yaml));
    progress.task_done(t);
  };
  const auto start = std::chrono::steady_clock::now();
  const std::vector<RunResult> runs = run_sweep(config, data, specs, tasks, threads, observer);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const double alpha = config.experiment.sp_alpha;
  write_file_atomically(out / "config.resolved.yaml", config_yaml);
  write_file_atomically(out / "regimes.csv", regimes_csv(data));
  write_file_atomically(out / "rewards.csv", rewards_csv(runs, data));
  write_file_atomically(out / "forgetting.csv", forgetting_csv(runs, data, alpha));
  write_file_atomically(out / "stability_plasticity.csv", stability_plasticity_csv(runs, alpha));
  write_file_atomically(out / "learning_curves.csv", learning_curves_csv(runs, data));
  write_file_atomically(out / "summary.csv", summary_csv(runs, data, alpha));

  std::cout << "Table IV analogue: average reward per step on each regime's eval split after training through "
            << data.regimes[tasks.back()].config.name << " (mean ± std over seeds)\n\n"
            << final_reward_table(runs, data) << "\n"
            << specs.size() << " runs in " << format_fixed(seconds, 1) << " s; results in " << out.string() << "\n";
  return 0;
}

}  // namespace

Command add_train_command(CLI::App& app) {
  auto options = std::make_shared<TrainOptions>();
  CLI::App* sub =
      app.add_subcommand("train", "Train the run matrix (methods x lambda x seeds) sequentially over the regimes");
  sub->add_option("config", options->config, "experiment YAML file (e.g. configs/paper.yaml)")->required();
  sub->add_option("--out", options->out, "output directory (default: results/<name>)");
  sub->add_option("--tasks", options->tasks, "regimes to train on, in order, e.g. T1,T2 (default: all)");
  sub->add_flag("--force", options->force, "overwrite the results already in --out");
  add_run_selection_options(*sub, options->selection, true);
  add_set_option(*sub, options->overrides);
  return {sub, [options] { return run_train(*options); }};
}

}  // namespace otec::app
