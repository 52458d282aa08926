// `otec-crl ablate`: PPO+EWC for each λ of the sweep (λ = 0 is the PPO baseline bit for
// bit), the same outputs as `train`, and the Table V analogue (S = R_T1, P = R_T4 per λ).
#include <iostream>

#include "app/command.hpp"
#include "app/sweep_command.hpp"
#include "core/common/format.hpp"
#include "core/experiment/results_csv.hpp"
#include "core/experiment/results_io.hpp"

namespace otec::app {
namespace {

int run_ablate(const SweepOptions& options) {
  const bool lambdas_given = !options.selection.lambdas.empty();
  const ConfigAdjustment adjust = [lambdas_given](Config& config) {
    config.experiment.methods = {"ppo_ewc"};
    if (!lambdas_given) config.experiment.lambda = config.experiment.ablation_lambda;
  };
  if (options.list_runs) return list_sweep_runs(options, adjust);
  const SweepOutcome r = run_sweep_command(options, "ablation", adjust);
  const auto complete = complete_runs(r.runs);
  const std::string& first = r.data.regimes[r.tasks.front()].config.name;
  const std::string& last = r.data.regimes[r.tasks.back()].config.name;
  if (!complete.empty()) {
    std::cout << "Table V analogue: EWC strength λ — stability S = R_" << first << " and plasticity P = R_" << last
              << " after training through " << last << " (mean ± std over seeds)\n\n"
              << ablation_table(complete, r.config.experiment.sp_alpha) << "\n";
  }
  std::cout << complete.size() << " of " << r.runs.size() << " runs complete in " << format_fixed(r.seconds, 1)
            << " s; results in " << r.out.string() << "\n";
  return r.exit_status;
}

}  // namespace

Command add_ablate_command(CLI::App& app) {
  auto options = std::make_shared<SweepOptions>();
  options->command = "ablate";
  options->config = "configs/paper.yaml";
  CLI::App* sub = app.add_subcommand("ablate", "Sweep the EWC strength lambda with PPO+EWC (Table V)");
  sub->add_option("config", options->config, "experiment YAML file (default: configs/paper.yaml)");
  add_sweep_options(*sub, *options, false);
  return {sub, [options] { return run_ablate(*options); }};
}

}  // namespace otec::app
