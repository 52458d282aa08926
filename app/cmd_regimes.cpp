// `otec-crl regimes`: build the thermal regimes from the SST data and print Table III.
#include <spdlog/spdlog.h>

#include <filesystem>
#include <iostream>

#include "app/command.hpp"
#include "app/output_lock.hpp"
#include "core/common/atomic_file.hpp"
#include "core/common/errors.hpp"
#include "core/experiment/config.hpp"
#include "core/experiment/regime_report.hpp"

namespace otec::app {
namespace {

struct RegimesOptions {
  std::string config;
  std::string out;
  std::string features;
  std::vector<std::string> overrides;
};

void ensure_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw RunError("cannot create output directory " + dir.string() + ": " + ec.message());
}

int run_regimes(const RegimesOptions& options) {
  const Config config = load_config(options.config, options.overrides);
  const ExperimentData data = prepare_experiment(config);
  std::cout << "Table III analogue: regimes of " << options.config << " (SST from " << config.pipeline.data.sst.files
            << ")\n\n"
            << regimes_table(data);
  if (!options.out.empty()) {
    ensure_directory(options.out);
    const OutputLock lock(options.out);  // regimes.csv may sit in a train directory being written
    const auto path = std::filesystem::path(options.out) / "regimes.csv";
    write_file_atomically(path, regimes_csv(data));
    spdlog::info("wrote {}", path.string());
  }
  if (!options.features.empty()) {
    const auto parent = std::filesystem::path(options.features).parent_path();
    if (!parent.empty()) ensure_directory(parent);
    write_file_atomically(options.features, features_csv(data.regimes));
    spdlog::info("wrote {}", options.features);
  }
  return 0;
}

}  // namespace

Command add_regimes_command(CLI::App& app) {
  auto options = std::make_shared<RegimesOptions>();
  CLI::App* sub =
      app.add_subcommand("regimes", "Build the thermal regimes from the SST data and print the Table III analogue");
  sub->add_option("config", options->config, "experiment YAML file (e.g. configs/paper.yaml)")->required();
  sub->add_option("--out", options->out, "write DIR/regimes.csv");
  sub->add_option("--features", options->features, "write every sample (raw and standardized features) as CSV");
  add_set_option(*sub, options->overrides);
  return {sub, [options] { return run_regimes(*options); }};
}

}  // namespace otec::app
