// `otec-crl train`: sequential training over the regimes, evaluation after each task.
#include <spdlog/spdlog.h>

#include <chrono>
#include <iostream>

#include "app/command.hpp"
#include "app/run_options.hpp"
#include "core/common/errors.hpp"
#include "core/common/format.hpp"
#include "core/common/text_table.hpp"
#include "core/experiment/protocol.hpp"

namespace otec::app {
namespace {

struct TrainOptions {
  std::string config;
  std::string methods = "ppo";
  std::string seeds;
  std::string tasks;
  std::vector<std::string> overrides;
};

std::string task_table(const ExperimentData& data, const std::vector<double>& rewards) {
  TextTable table({"eval on", "avg reward", "oracle", "random", "normalized"});
  for (std::size_t k = 0; k < rewards.size(); ++k) {
    table.add_row({data.regimes[k].config.name, format_fixed(rewards[k], 4), format_fixed(data.oracle_eval[k], 4),
                   format_fixed(data.random_eval[k], 4),
                   format_fixed(normalized_score(rewards[k], data.oracle_eval[k], data.random_eval[k]), 3)});
  }
  return table.render();
}

int run_train(const TrainOptions& options) {
  const Config config = load_config(options.config, options.overrides);
  const auto methods = parse_methods(options.methods, {"ppo"});
  const std::vector<int> seeds = options.seeds.empty() ? config.experiment.seeds : parse_seeds(options.seeds);
  const ExperimentData data = prepare_experiment(config);
  std::vector<std::size_t> tasks;
  if (options.tasks.empty()) {
    for (std::size_t k = 0; k < data.regimes.size(); ++k) tasks.push_back(k);
  } else {
    for (const auto& name : split_list(options.tasks)) {
      try {
        tasks.push_back(data.index_of(name));
      } catch (const InputError& e) {
        throw InputError(std::string("--tasks: ") + e.what());
      }
    }
  }
  const auto start = std::chrono::steady_clock::now();
  RunObserver observer;
  observer.task_done = [&](const RunSpec& spec, std::size_t j, long steps, const std::vector<double>& rewards) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "\n[" << spec.label() << "] after task " << j + 1 << " (" << data.regimes[tasks[j]].config.name << ", "
              << steps << " steps), " << format_fixed(elapsed, 1) << " s\n"
              << task_table(data, rewards) << std::flush;
  };
  for (const auto& method : methods) {
    for (int seed : seeds) run_protocol(config, data, {method, 0.0, seed}, tasks, nullptr, observer);
  }
  return 0;
}

}  // namespace

Command add_train_command(CLI::App& app) {
  auto options = std::make_shared<TrainOptions>();
  CLI::App* sub = app.add_subcommand("train", "Train sequentially over the regimes and evaluate after each task");
  sub->add_option("config", options->config, "experiment YAML file (e.g. configs/paper.yaml)")->required();
  sub->add_option("--methods", options->methods, "methods to run: ppo")->capture_default_str();
  sub->add_option("--seeds", options->seeds, "seeds: a range 42-46 or a list 42,43 (default: experiment.seeds)");
  sub->add_option("--tasks", options->tasks, "regimes to train on, in order, e.g. T1,T2 (default: all)");
  add_set_option(*sub, options->overrides);
  return {sub, [options] { return run_train(*options); }};
}

}  // namespace otec::app
