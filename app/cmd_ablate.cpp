// `otec-crl ablate`: one method (PPO+EWC unless --method) for each λ of the sweep (λ = 0 is
// the PPO baseline bit for bit), the same outputs as `train`, and the Table V analogue
// (S = R_T1, P = R_T4 per λ).
#include <iostream>

#include "app/command.hpp"
#include "app/sweep_command.hpp"
#include "core/common/errors.hpp"
#include "core/common/format.hpp"
#include "core/experiment/method_table.hpp"
#include "core/experiment/results_csv.hpp"
#include "core/experiment/results_io.hpp"

namespace otec::app {
namespace {

int run_ablate(const SweepOptions& options, const std::string& method) {
  try {
    method_info(method);
  } catch (const InputError& e) {
    throw InputError(std::string("--method: ") + e.what());
  }
  if (!has_strength(method)) {
    throw InputError("--method " + method + ": has no strength λ to sweep (choose a regularized method)");
  }
  const bool lambdas_given = !options.selection.lambdas.empty();
  const ConfigAdjustment adjust = [lambdas_given, method](Config& config) {
    config.experiment.methods = {method};
    if (!lambdas_given) config.experiment.lambda = config.experiment.ablation_lambda;
  };
  if (options.list_runs) return list_sweep_runs(options, adjust);
  const SweepOutcome r = run_sweep_command(options, "ablation", adjust);
  const auto complete = complete_runs(r.runs);
  const std::string& first = r.data.regimes[r.tasks.front()].config.name;
  const std::string& last = r.data.regimes[r.tasks.back()].config.name;
  if (!complete.empty()) {
    std::cout << "Table V analogue: " << method_info(method).display << " strength λ — stability S = R_" << first
              << " and plasticity P = R_" << last << " after training through " << last
              << " (mean ± std over seeds)\n\n"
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
  auto method = std::make_shared<std::string>("ppo_ewc");
  CLI::App* sub = app.add_subcommand("ablate", "Sweep the strength lambda of one method, PPO+EWC by default (Table V)");
  sub->add_option("config", options->config, "experiment YAML file (default: configs/paper.yaml)");
  sub->add_option("--method", *method, "the regularized method to sweep (default: ppo_ewc; the list is below)");
  add_sweep_options(*sub, *options, false);
  sub->footer(methods_help());
  return {sub, [options, method] { return run_ablate(*options, *method); }};
}

}  // namespace otec::app
