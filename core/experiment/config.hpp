#pragma once
// The experiment file: every section of the YAML config in one struct, with its defaults.
// Each section's keys and meanings live beside its struct (describe()); this file only
// puts them together, loads and validates.
#include <filesystem>
#include <string>
#include <vector>

#include "core/cl/consolidation_config.hpp"
#include "core/common/yaml_config.hpp"
#include "core/control/controller_config.hpp"
#include "core/env/env_config.hpp"
#include "core/experiment/experiment_config.hpp"
#include "core/experiment/method_settings.hpp"
#include "core/life/life_config.hpp"
#include "core/rl/ppo_config.hpp"
#include "core/rl/sac_config.hpp"
#include "core/sst/regime.hpp"

namespace otec {

struct Config {
  std::string name = "experiment";  // names the default output directory results/<name>
  PipelineConfig pipeline{{}, {}, {}, default_regimes()};
  EnvConfig env;
  NetworkConfig network;
  PpoConfig ppo;
  SacConfig sac;  // the SAC learner's (methods sac, ...)
  // The continual-learning methods' sections (ewc, l2, …), each of its method's own settings
  // type, as the method table lists them.
  MethodSettings method_settings = default_method_settings();
  ConsolidationConfig cl;
  ControllerConfig controllers;
  LifeConfig life;  // the plant's life hour by hour (docs/plant_life.md)
  ExperimentConfig experiment;
  // Whether anything of docs/experiments.md departs from the paper's protocol: then the stream's
  // outputs (online reward, consolidations) are written too.
  bool nonstationary() const {
    return experiment.protocol != "sequential" || !cl.at_boundaries() || cl.shift_schedule();
  }
};

// Why experiment.methods cannot run under experiment.protocol ("" if they can): the
// single-task and multitask references are defined for the sequential protocol.
std::string protocol_method_problem(const ExperimentConfig& experiment);

void describe(ConfigVisitor& v, Config& c);

// A method's settings: `key` is its table entry's section, `Settings` the struct its header defines.
template <typename Settings>
const Settings& settings(const Config& c, const std::string& key) {
  return c.method_settings.get<Settings>(key);
}
template <typename Settings>
Settings& settings(Config& c, const std::string& key) {
  return c.method_settings.get<Settings>(key);
}

// Reads `file`, applies `--set` overrides in order, validates. Throws InputError.
Config load_config(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

// The same for config text (a checkpoint's), `origin` naming it in errors.
Config load_config_text(const std::string& yaml, const std::string& origin,
                        const std::vector<std::string>& overrides = {});

// Semantic checks (ranges, uniqueness); `marks` points errors at file:line:column.
void validate_config(const Config& config, const ConfigMarks& marks);

std::string resolved_config_yaml(Config config);

// Every key with its default and meaning, as a Markdown table (docs/configuration.md).
std::string config_keys_markdown();

}  // namespace otec
