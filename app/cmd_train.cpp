// `otec-crl train`: the run matrix (methods × λ × seeds) trained sequentially over the
// regimes, in parallel; writes the CSVs, checkpoints and the Table IV analogue.
#include <iostream>

#include "app/command.hpp"
#include "app/sweep_command.hpp"
#include "core/common/format.hpp"
#include "core/experiment/results_csv.hpp"
#include "core/experiment/results_io.hpp"

namespace otec::app {
namespace {

int run_train(const SweepOptions& options) {
  if (options.list_runs) return list_sweep_runs(options, nullptr);
  const SweepOutcome r = run_sweep_command(options, "", nullptr);
  const auto complete = complete_runs(r.runs);
  if (!complete.empty()) {
    std::cout << "Table IV analogue: average reward per step on each regime's eval split after training through "
              << r.data.regimes[r.tasks.back()].config.name << " (mean ± std over seeds)\n\n"
              << final_reward_table(complete, r.data) << "\n";
  }
  std::cout << complete.size() << " of " << r.runs.size() << " runs complete in " << format_fixed(r.seconds, 1)
            << " s; results in " << r.out.string() << "\n";
  return r.exit_status;
}

}  // namespace

Command add_train_command(CLI::App& app) {
  auto options = std::make_shared<SweepOptions>();
  options->command = "train";
  CLI::App* sub =
      app.add_subcommand("train", "Train the run matrix (methods x lambda x seeds) sequentially over the regimes");
  sub->add_option("config", options->config, "experiment YAML file (e.g. configs/paper.yaml)")->required();
  add_sweep_options(*sub, *options, true);
  sub->footer(methods_help());
  return {sub, [options] { return run_train(*options); }};
}

}  // namespace otec::app
