#include "core/experiment/config.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/common/errors.hpp"
#include "core/common/format.hpp"
#include "core/control/life_controllers.hpp"
#include "core/env/plant.hpp"
#include "core/experiment/config_check.hpp"
#include "core/experiment/method_table.hpp"
#include "core/sst/cf_time.hpp"

namespace otec {

void describe(ConfigVisitor& v, Config& c) {
  v.field({"name", &c.name, "experiment name; default output directory results/<name>"});
  v.section("data", "SST input", [&c](ConfigVisitor& s) { describe(s, c.pipeline.data); });
  v.section("features", "windows and state features", [&c](ConfigVisitor& s) { describe(s, c.pipeline.features); });
  v.section("split", "train/eval split", [&c](ConfigVisitor& s) { describe(s, c.pipeline.split); });
  v.section_list("regimes",
                 "thermal regimes, trained in this order (default: the four COADS regimes of configs/paper.yaml)",
                 make_section_list(c.pipeline.regimes, [](ConfigVisitor& s, RegimeConfig& r) { describe(s, r); }));
  v.section("env", "OTEC environment", [&c](ConfigVisitor& s) { describe(s, c.env); });
  describe_plant_sections(v, c.env);
  v.section("network", "actor and critic MLPs", [&c](ConfigVisitor& s) { describe(s, c.network); });
  v.section("ppo", "PPO hyperparameters", [&c](ConfigVisitor& s) { describe(s, c.ppo); });
  v.section("sac", "SAC hyperparameters (the sac learner's methods)", [&c](ConfigVisitor& s) { describe(s, c.sac); });
  c.method_settings.describe(v);
  v.section("cl", "when regularizers consolidate and how strongly (docs/experiments.md)",
            [&c](ConfigVisitor& s) { describe(s, c.cl); });
  v.section("controllers", "classical supervisory controllers (design_point, extremum_seeking, model_based)",
            [&c](ConfigVisitor& s) { describe(s, c.controllers); });
  v.section("life", "a closed-cycle plant hour by hour over its life at one site (docs/plant_life.md)",
            [&c](ConfigVisitor& s) { describe(s, c.life); });
  v.section("experiment", "protocol and runs", [&c](ConfigVisitor& s) { describe(s, c.experiment); });
}

namespace {

void validate_window(const WindowConfig& w, const ConfigCheck& check) {
  const std::pair<const char*, int> fields[] = {{"lat_cells", w.lat_cells},   {"lon_cells", w.lon_cells},
                                                {"time_steps", w.time_steps}, {"lat_stride", w.lat_stride},
                                                {"lon_stride", w.lon_stride}, {"time_stride", w.time_stride}};
  for (const auto& [key, value] : fields) {
    check.require(value > 0, std::string("features.window.") + key,
                  "must be a positive integer, got " + std::to_string(value));
  }
}

void validate_regime(const RegimeConfig& r, const std::string& path, const ConfigCheck& check) {
  check.require(!r.name.empty(), path + ".name", "must not be empty");
  const auto& lat = r.region.lat;
  check.require(lat.size() == 2, path + ".region.lat", "expected [south, north]");
  check.require(lat[0] >= -90 && lat[1] <= 90, path + ".region.lat", "latitudes must lie in -90..90");
  check.require(lat[0] <= lat[1], path + ".region.lat",
                "inverted range [" + format_double(lat[0]) + ", " + format_double(lat[1]) + "]: give [south, north]");
  const auto& lon = r.region.lon;
  check.require(lon.size() == 2, path + ".region.lon", "expected [west, east]");
  check.require(lon[0] <= lon[1], path + ".region.lon",
                "inverted range [" + format_double(lon[0]) + ", " + format_double(lon[1]) +
                    "]: give [west, east]; to cross the dateline write e.g. [160, 200]");
  check.require(lon[1] - lon[0] <= 360, path + ".region.lon", "spans more than 360 degrees");
  check.require(!r.months.empty(), path + ".months", "must list at least one month");
  for (int m : r.months)
    check.require(m >= 1 && m <= 12, path + ".months", "month " + std::to_string(m) + " is not in 1..12");
  if (!r.time_range.empty()) {
    check.require(r.time_range.size() == 2, path + ".time_range", "expected [first, last] dates");
    CalendarDate first, last;
    try {
      first = parse_iso_date(r.time_range[0]);
      last = parse_iso_date(r.time_range[1]);
    } catch (const std::invalid_argument& e) {
      check.require(false, path + ".time_range", e.what());
    }
    check.require(!(last < first), path + ".time_range", "the first date is after the last");
  }
  check.require(std::isfinite(r.reward.flow_penalty) && std::isfinite(r.reward.pressure_penalty), path + ".reward",
                "penalties must be finite numbers");
}

void validate_learning(const Config& c, const ConfigCheck& check) {
  check.require(c.env.pumping_loss > 0, "env.pumping_loss",
                "must be positive, got " + format_double(c.env.pumping_loss));
  // Every plant's section is checked, whichever plant runs (a typo waits for no switch of env.plant).
  for (const PlantInfo& plant : known_plants()) {
    if (plant.problem == nullptr) continue;
    if (const auto problem = plant.problem(c.env))
      check.require(false, plant.section + "." + problem->first, problem->second);
  }
  check.require(!c.network.hidden.empty(), "network.hidden", "must list at least one hidden layer width");
  for (int w : c.network.hidden)
    check.require(w > 0, "network.hidden", "widths must be positive, got " + std::to_string(w));
  check.require(std::isfinite(c.network.log_std_init), "network.log_std_init", "must be a finite number");
  const PpoConfig& p = c.ppo;
  check.require(p.learning_rate > 0, "ppo.learning_rate", "must be positive");
  check.require(p.n_steps > 1, "ppo.n_steps", "must be at least 2");
  check.require(p.batch_size > 1, "ppo.batch_size", "must be at least 2 (advantages are normalized per minibatch)");
  check.require(p.n_epochs > 0, "ppo.n_epochs", "must be positive");
  check.require(p.gamma >= 0 && p.gamma <= 1, "ppo.gamma", "must lie in [0, 1]");
  check.require(p.gae_lambda >= 0 && p.gae_lambda <= 1, "ppo.gae_lambda", "must lie in [0, 1]");
  check.require(p.clip_range > 0, "ppo.clip_range", "must be positive");
  check.require(p.vf_coef >= 0, "ppo.vf_coef", "must not be negative");
  check.require(p.ent_coef >= 0, "ppo.ent_coef", "must not be negative");
  check.require(p.max_grad_norm > 0, "ppo.max_grad_norm", "must be positive");
  check.require(p.adam_eps > 0, "ppo.adam_eps", "must be positive");
  const SacConfig& q = c.sac;
  check.require(q.learning_rate > 0, "sac.learning_rate", "must be positive");
  check.require(q.batch_size > 0, "sac.batch_size", "must be positive");
  check.require(q.buffer_size > 0, "sac.buffer_size", "must be positive");
  check.require(q.gamma >= 0 && q.gamma <= 1, "sac.gamma", "must lie in [0, 1]");
  check.require(q.polyak >= 0 && q.polyak <= 1, "sac.polyak", "must lie in [0, 1]");
  check.require(q.start_steps >= 0, "sac.start_steps", "must not be negative");
  check.require(q.update_after >= 1, "sac.update_after", "must be at least 1 (a gradient step needs a transition)");
  check.require(q.update_every > 0, "sac.update_every", "must be positive");
  check.require(std::isfinite(q.initial_log_alpha), "sac.initial_log_alpha", "must be finite");
  check.require(std::isfinite(q.target_entropy), "sac.target_entropy", "must be finite");
  check.require(q.adam_eps > 0, "sac.adam_eps", "must be positive");
  check.require(q.max_grad_norm >= 0, "sac.max_grad_norm", "must not be negative (0: no clip)");
  const ExperimentConfig& e = c.experiment;
  check.require(e.timesteps_per_task > 0, "experiment.timesteps_per_task", "must be positive");
  check.require(e.checkpoint_every >= 0, "experiment.checkpoint_every", "must not be negative (0: task ends only)");
  check.require(!e.seeds.empty(), "experiment.seeds", "must list at least one seed");
  for (int s : e.seeds) {
    check.require(s >= 0, "experiment.seeds", "seeds must not be negative, got " + std::to_string(s));
  }
  check.require(!e.methods.empty(), "experiment.methods", "must list at least one method");
  for (const auto& m : e.methods) {
    try {
      method_info(m);
    } catch (const InputError& error) {
      check.require(false, "experiment.methods", error.what());
    }
    check.require(method_info(m).kind != MethodKind::controller || plant_info(c.env.plant).perturb != nullptr,
                  "experiment.methods", "the controller " + m + " " + controller_plants_hint());
  }
  for (double l : e.lambda) check.require(l >= 0, "experiment.lambda", "must not be negative, got " + format_double(l));
  check.require(!e.ablation_lambda.empty(), "experiment.ablation_lambda", "must list at least one value");
  for (double l : e.ablation_lambda) {
    check.require(l >= 0, "experiment.ablation_lambda", "must not be negative, got " + format_double(l));
  }
  check.require(e.eval_interval >= 0, "experiment.eval_interval", "must not be negative");
  check.require(e.cycles >= 1, "experiment.cycles", "must be at least 1, got " + std::to_string(e.cycles));
  const long task_steps = (e.timesteps_per_task + p.n_steps - 1) / p.n_steps * static_cast<long>(p.n_steps);
  check.require(!e.gradual() || (e.transition_steps >= 1 && e.transition_steps <= task_steps),
                "experiment.transition_steps",
                "must lie in 1.." + std::to_string(task_steps) + " (the env steps of a task), got " +
                    std::to_string(e.transition_steps));
  const ConsolidationConfig& cl = c.cl;
  check.require(cl.consolidate_every >= 1, "cl.consolidate_every", "must be positive");
  check.require(cl.importance_sample >= 1, "cl.importance_sample", "must be at least 1");
  check.require(cl.detector.delta >= 0 && std::isfinite(cl.detector.delta), "cl.detector.delta",
                "must be a finite number ≥ 0 (°C), got " + format_double(cl.detector.delta));
  check.require(cl.detector.threshold > 0 && std::isfinite(cl.detector.threshold), "cl.detector.threshold",
                "must be positive (°C), got " + format_double(cl.detector.threshold));
  check.require(cl.detector.min_gap >= 0, "cl.detector.min_gap", "must not be negative");
  check.require(e.sp_alpha >= 0 && e.sp_alpha <= 1, "experiment.sp_alpha", "must lie in [0, 1]");
  // Each method's section, whether or not experiment.methods lists it: a key set is a key checked.
  for (const MethodInfo& method : known_methods()) {
    if (method.validate != nullptr) method.validate(c, check);
  }
}

}  // namespace

void validate_config(const Config& c, const ConfigMarks& marks) {
  const ConfigCheck check(marks);
  check.require(!c.name.empty(), "name", "must not be empty");
  check.require(c.name.find('/') == std::string::npos, "name", "must not contain '/'");
  const FeatureConfig& f = c.pipeline.features;
  validate_window(f.window, check);
  check.require(f.min_valid_fraction >= 0 && f.min_valid_fraction <= 1, "features.min_valid_fraction",
                "must lie in [0, 1], got " + format_double(f.min_valid_fraction));
  check.require(f.delta_t_scale > 0, "features.delta_t_scale",
                "must be positive, got " + format_double(f.delta_t_scale));
  const double depth = c.pipeline.data.cold_water.depth;
  check.require(std::isfinite(depth) && depth > 0, "data.cold_water.depth",
                "must be a depth below the surface, > 0 m, got " + format_double(depth));
  const double tf = c.pipeline.split.train_fraction;
  check.require(tf > 0 && tf <= 1, "split.train_fraction", "must lie in (0, 1], got " + format_double(tf));
  check.require(!c.pipeline.regimes.empty(), "regimes", "must list at least one regime");
  std::set<std::string> names;
  for (std::size_t i = 0; i < c.pipeline.regimes.size(); ++i) {
    const RegimeConfig& r = c.pipeline.regimes[i];
    const std::string path = "regimes[" + std::to_string(i) + "]";
    validate_regime(r, path, check);
    check.require(names.insert(r.name).second, path + ".name", "duplicate regime name '" + r.name + "'");
  }
  if (const auto problem = life_problem(c.life)) check.require(false, "life." + problem->first, problem->second);
  for (const std::string& controller : c.life.controllers) {
    check.require(
        find_life_controller(controller) != nullptr, "life.controllers",
        "unknown controller '" + controller + "' (have: design_schedule, esc_schedule, gain_scheduled, rls_model)");
  }
  validate_learning(c, check);
}

Config load_config(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  Config config;
  const DescribeRoot root = [&config](ConfigVisitor& v) { describe(v, config); };
  const ConfigMarks marks = read_yaml_config(file, root);
  for (const auto& assignment : overrides) apply_override(assignment, root);
  validate_config(config, marks);
  return config;
}

Config load_config_text(const std::string& yaml, const std::string& origin, const std::vector<std::string>& overrides) {
  Config config;
  const DescribeRoot root = [&config](ConfigVisitor& v) { describe(v, config); };
  const ConfigMarks marks = read_yaml_config_text(yaml, origin, root);
  for (const auto& assignment : overrides) apply_override(assignment, root);
  validate_config(config, marks);
  return config;
}

std::string protocol_method_problem(const ExperimentConfig& e) {
  if (e.protocol == "sequential") return "";
  for (const auto& m : e.methods) {
    if (method_info(m).kind == MethodKind::reference) {
      return "the reference " + m + " is defined for the sequential protocol only (experiment.protocol: " + e.protocol +
             ")";
    }
  }
  return "";
}

std::string resolved_config_yaml(Config config) {
  return write_yaml_config([&config](ConfigVisitor& v) { describe(v, config); });
}

}  // namespace otec

namespace otec {

std::string config_keys_markdown() {
  Config defaults;
  std::string out = "| key | default | meaning |\n|---|---|---|\n";
  for (const auto& key : list_config_keys([&defaults](ConfigVisitor& v) { describe(v, defaults); })) {
    const std::string value = key.required                ? "(required)"
                              : key.default_value.empty() ? ""
                                                          : "`" + key.default_value + "`";
    out += "| `" + key.path + "` | " + value + " | " + key.doc + " |\n";
  }
  return out;
}

}  // namespace otec
