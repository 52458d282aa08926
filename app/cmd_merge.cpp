// `otec-crl merge OUT DIR...`: combines the outputs of `--shard K/N` runs into the results
// of the whole run matrix, byte-identical to one unsharded run.
#include <spdlog/spdlog.h>

#include <iostream>

#include "app/command.hpp"
#include "app/output_directory.hpp"
#include "core/common/errors.hpp"
#include "core/experiment/continual_metrics.hpp"
#include "core/experiment/merge.hpp"
#include "core/experiment/results_csv.hpp"

namespace otec::app {
namespace {

struct MergeOptions {
  std::string out;
  std::vector<std::string> shards;
  bool force = false;
};

int run_merge(const MergeOptions& options) {
  namespace fs = std::filesystem;
  std::vector<ResultSet> shards;
  for (const auto& dir : options.shards) {
    std::error_code ec;
    if (fs::exists(options.out, ec) && fs::equivalent(options.out, dir, ec)) {
      throw InputError("merge: OUT " + options.out + " is also a shard directory; choose another");
    }
    shards.push_back(load_results(dir));
  }
  const MergedResults merged = merge_results(std::move(shards));
  const OutputLock lock = prepare_output_directory(options.out, options.force);
  const ResultSet& r = merged.results;
  write_result_files(options.out, r.config_yaml, r.regimes_text, r.runs, r.reference, r.config.experiment.sp_alpha);
  copy_checkpoints(merged, options.out);
  if (const std::string note = missing_reference_note(complete_runs(r.runs)); !note.empty()) spdlog::info("{}", note);
  std::cout << "Merged " << r.runs.size() << " runs from " << options.shards.size() << " shard director"
            << (options.shards.size() == 1 ? "y" : "ies") << " into " << options.out << "\n\n"
            << final_reward_table(r.runs, r.reference);
  return 0;
}

}  // namespace

Command add_merge_command(CLI::App& app) {
  auto options = std::make_shared<MergeOptions>();
  CLI::App* sub = app.add_subcommand("merge", "Combine the outputs of --shard K/N runs into one results directory");
  sub->add_option("out", options->out, "output directory for the merged results")->required();
  sub->add_option("shards", options->shards, "the shard output directories (train/ablate --shard K/N --out DIR)")
      ->required();
  sub->add_flag("--force", options->force, "overwrite the results already in OUT");
  return {sub, [options] { return run_merge(*options); }};
}

}  // namespace otec::app
