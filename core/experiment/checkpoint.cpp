#include "core/experiment/checkpoint.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <tuple>

#include "core/cl/ewc.hpp"
#include "core/common/atomic_file.hpp"
#include "core/common/errors.hpp"
#include "core/common/format.hpp"
#include "core/experiment/checkpoint_file.hpp"
#include "core/rl/actor_critic.hpp"
#include "core/rl/sac_network.hpp"

namespace otec {
namespace {

std::string layer_shapes(const MlpShape& shape) {
  std::vector<std::string> parts;
  for (const auto& l : shape.layers()) parts.push_back(std::to_string(l.out) + "x" + std::to_string(l.in));
  return join(parts, ",");
}

// "T1,T2" → {"T1", "T2"}; "" → {}.
std::vector<std::string> split_names(const std::string& names) {
  std::vector<std::string> out;
  if (names.empty()) return out;
  std::size_t start = 0;
  for (std::size_t comma; (comma = names.find(',', start)) != std::string::npos; start = comma + 1) {
    out.push_back(names.substr(start, comma - start));
  }
  out.push_back(names.substr(start));
  return out;
}

Eigen::VectorXf to_floats(const double* values, std::size_t count) {
  return Eigen::Map<const Eigen::VectorXd>(values, static_cast<Eigen::Index>(count)).cast<float>();
}

}  // namespace

std::string run_directory_name(const RunSpec& spec) {
  return spec.method + "_l" + format_double(spec.lambda) + "_s" + std::to_string(spec.seed);
}

std::string checkpoint_file_name(const std::string& regime, std::size_t cycle) {
  return "after_" + regime + (cycle > 0 ? "_cycle" + std::to_string(cycle) : std::string()) + ".nc";
}

Checkpoint make_checkpoint(const TaskSnapshot& t, const ExperimentData& data, const std::string& config_yaml) {
  Checkpoint c;
  if (data.protocol.passes > 1) c.cycle = cycle_of(t.task, t.history.tasks.size(), data.protocol.passes);
  c.method = t.spec.method;
  c.lambda = t.spec.lambda;
  c.seed = t.spec.seed;
  c.task_index = static_cast<int>(t.task);
  c.trained_through = t.regime;
  c.learner = t.agent.kind();
  c.observation_size = t.agent.observation_size();
  c.action_size = t.agent.action_size();
  c.network = t.agent.network_config();
  c.parameters = t.agent.parameters();
  c.learner_state = t.agent.state();
  if (t.hooks != nullptr) c.method_state = t.hooks->state();
  for (const auto& regime : data.regimes) {
    c.regime_names.push_back(regime.config.name);
    c.standardization.push_back(regime.standardization);
  }
  c.config_yaml = config_yaml;
  for (std::size_t j = 0; j <= t.task; ++j) c.task_order.push_back(data.regimes[t.history.tasks[j]].config.name);
  c.history = t.history;
  if (!c.history.plant.empty()) c.plant_quantities = data.protocol.plant->reported_names();
  c.task_steps = t.within_task ? t.steps : 0;
  c.protocol_state = t.protocol_state;
  return c;
}

// The parts of a checkpoint, each writing and reading its own variables and attributes (the
// layout is docs/checkpoints.md's; the order of the parts is the order in the file).
namespace {

using Writer = CheckpointFileWriter;
using Reader = CheckpointFileReader;

// Which run, after which task, with which config, in which format.
void write_identity(Writer& nc, const Checkpoint& c) {
  nc.integer("format_version", c.format_version);
  nc.text("method", c.method);
  nc.text("learner", learner_name(c.learner));
  nc.real("lambda", c.lambda);
  nc.integer("seed", c.seed);
  nc.integer("task_index", c.task_index);
  if (c.cycle > 0) nc.integer("cycle", static_cast<long long>(c.cycle));
  nc.text("trained_through", c.trained_through);
  nc.text("config_yaml", c.config_yaml);
  nc.text("Conventions", "otec-crl checkpoint");
}

void read_identity(const Reader& in, Checkpoint& c, const std::filesystem::path& path) {
  c.format_version = static_cast<int>(in.integer("format_version"));
  if (c.format_version != kCheckpointFormatVersion) {
    throw InputError(path.string() + ": checkpoint format version " + std::to_string(c.format_version) +
                     " is not supported (this otec-crl reads version " + std::to_string(kCheckpointFormatVersion) +
                     ")");
  }
  c.method = in.text("method");
  // Absent in the checkpoints written before SAC: they are PPO's.
  std::string learner = in.optional_text("learner");
  if (learner.empty()) learner = "ppo";
  if (learner != "ppo" && learner != "sac") in.fail("learner '" + learner + "'");
  c.learner = learner == "sac" ? LearnerKind::sac : LearnerKind::ppo;
  c.lambda = in.real("lambda");
  c.seed = static_cast<int>(in.integer("seed"));
  c.task_index = static_cast<int>(in.integer("task_index"));
  if (in.has_attribute("cycle")) c.cycle = static_cast<std::size_t>(in.integer("cycle"));
  c.trained_through = in.text("trained_through");
  c.config_yaml = in.text("config_yaml");
}

// The layer shapes and offsets of a learner's flat parameters, as attributes for readers.
struct ParameterLayout {
  std::string description;                                 // the long name of `parameters`
  std::vector<std::pair<std::string, std::string>> texts;  // e.g. actor_layers
  std::vector<std::pair<std::string, Eigen::Index>> offsets;
  Eigen::Index count = 0, log_std_offset = -1;  // log σ's place (PPO's state-independent σ), or −1
};

ParameterLayout parameter_layout(const Checkpoint& c) {
  ParameterLayout layout;
  if (c.learner == LearnerKind::sac) {
    const SacNetwork<float> net(c.observation_size, c.network, c.action_size);
    layout.description = "flat parameters [actor (mean, log_std) | critic_1 | critic_2]";
    layout.texts = {{"actor_layers", layer_shapes(net.actor().shape())},
                    {"critic_layers", layer_shapes(net.critic().shape())}};
    layout.offsets = {{"critic_1_offset", net.critic_offset(0)}, {"critic_2_offset", net.critic_offset(1)}};
    layout.count = net.parameter_count();
    return layout;
  }
  const ActorCritic<float> net(c.observation_size, c.network, c.action_size);
  layout.description = "flat parameters [actor | log_std | critic]";
  layout.texts = {{"actor_layers", layer_shapes(net.actor().shape())},
                  {"critic_layers", layer_shapes(net.critic().shape())}};
  layout.offsets = {{"log_std_offset", net.log_std_offset()}, {"critic_offset", net.critic_offset()}};
  layout.count = net.parameter_count();
  layout.log_std_offset = net.log_std_offset();
  return layout;
}

// The agent: its network's shape and its flat parameters, log σ beside them for readers.
void write_agent(Writer& nc, const Checkpoint& c) {
  const ParameterLayout layout = parameter_layout(c);
  const int params = nc.dim("parameter", static_cast<std::size_t>(c.parameters.size()));
  const int v_params = nc.var("parameters", NC_FLOAT, {params}, layout.description);
  nc.put(v_params, c.parameters.data());
  if (layout.log_std_offset >= 0) {
    const int v_log_std = nc.var("log_std", NC_FLOAT, {nc.dim("action", static_cast<std::size_t>(c.action_size))},
                                 "log standard deviation of the Gaussian policy");
    nc.put(v_log_std, c.parameters.data() + layout.log_std_offset);
  }
  nc.integer("observation_size", c.observation_size);
  nc.integer("action_size", c.action_size);
  nc.integers("hidden", c.network.hidden);
  nc.text("activation", c.network.activation);
  nc.real("log_std_init", c.network.log_std_init);
  if (c.network.squashed()) nc.text("distribution", c.network.distribution);
  for (const auto& [name, value] : layout.texts) nc.text(name, value);
  for (const auto& [name, value] : layout.offsets) nc.integer(name, value);
}

void read_agent(const Reader& in, Checkpoint& c) {
  c.observation_size = static_cast<int>(in.integer("observation_size"));
  c.action_size = static_cast<int>(in.integer("action_size"));
  c.network.hidden = in.integers("hidden");
  c.network.activation = in.text("activation");
  c.network.log_std_init = in.real("log_std_init");
  c.network.distribution = in.optional_text("distribution");
  if (c.network.distribution.empty()) c.network.distribution = "gaussian";
  if (c.network.distribution != "gaussian" && c.network.distribution != "tanh_gaussian") in.fail("distribution");
  // The four SST features, and T_c with features.cold_water.
  const bool known_size = c.observation_size == static_cast<int>(kFeatureCount) ||
                          c.observation_size == static_cast<int>(kFeatureCount) + 1;
  if (!known_size || c.action_size < 1 || c.action_size > kMaxActionSize) {
    in.fail("observation/action sizes " + std::to_string(c.observation_size) + "/" + std::to_string(c.action_size));
  }
  for (int w : c.network.hidden) {
    if (w <= 0) in.fail("hidden widths");
  }
  if (c.network.activation != "relu" && c.network.activation != "tanh") in.fail("activation");
  const ParameterLayout layout = parameter_layout(c);
  for (const auto& [name, value] : layout.texts) {
    if (in.text(name) != value) in.fail("layer shapes disagree with hidden");
  }
  c.parameters = in.floats("parameters", layout.count);
}

// The learner's state: each vector a variable (on the parameter axis when it has that length),
// each integer an attribute, each random stream an attribute rng_<name>.
void write_learner_state(Writer& nc, const Checkpoint& c) {
  const auto params = static_cast<Eigen::Index>(c.parameters.size());
  for (const auto& [name, values] : c.learner_state.vectors) {
    const int dim = values.size() == params ? nc.dim("parameter", static_cast<std::size_t>(params))
                                            : nc.dim(name + "_length", static_cast<std::size_t>(values.size()));
    const int v = nc.var(name, NC_FLOAT, {dim}, std::string(learner_name(c.learner)) + " learner state: " + name);
    if (values.size() > 0) nc.put(v, values.data());
  }
  for (const auto& [name, value] : c.learner_state.integers) nc.integer(name, value);
  for (const auto& [name, state] : c.learner_state.generators) nc.text("rng_" + name, state);
}

void read_learner_state(const Reader& in, Checkpoint& c) {
  const LearnerStateNames names = learner_state_names(c.learner);
  for (const std::string& name : names.vectors) {
    const std::vector<double> values = in.doubles(name);
    c.learner_state.vectors.emplace_back(name, to_floats(values.data(), values.size()));
  }
  for (const std::string& name : names.integers) c.learner_state.integers.emplace_back(name, in.integer(name));
  for (const std::string& name : names.generators)
    c.learner_state.generators.emplace_back(name, in.text("rng_" + name));
}

// The method hooks' state(): EWC's pairs (ewc_fisher, ewc_anchor) as the rows of the two matrices
// `fisher` and `anchor` (anchor × parameter, present and empty for every other method), every
// other float vector as `cl_<name>` (on the parameter axis when it has that length), named in the
// attribute method_state, and the counts as 64-bit integer variables `cl_<name>`, named in
// method_counts.
void write_method_state(Writer& nc, const Checkpoint& c) {
  const auto params = static_cast<Eigen::Index>(c.parameters.size());
  std::vector<const NamedVector*> fisher, anchor, other;
  for (const NamedVector& v : c.method_state) {
    if (v.name == kEwcFisherName) {
      fisher.push_back(&v);
    } else if (v.name == kEwcAnchorName) {
      anchor.push_back(&v);
    } else {
      other.push_back(&v);
    }
  }
  const int anchors = nc.dim("anchor", fisher.size());
  const int axis = nc.dim("parameter", static_cast<std::size_t>(params));
  const std::tuple<const char*, const char*, const std::vector<const NamedVector*>*> matrices[] = {
      {"fisher", "EWC diagonal Fisher per anchor", &fisher},
      {"anchor", "EWC anchor parameters theta* per anchor", &anchor}};
  for (const auto& [name, long_name, rows] : matrices) {
    const int v = nc.var(name, NC_FLOAT, {anchors, axis}, long_name);
    if (rows->empty()) continue;
    Eigen::MatrixXf columns(params, static_cast<Eigen::Index>(rows->size()));
    for (std::size_t a = 0; a < rows->size(); ++a) columns.col(static_cast<Eigen::Index>(a)) = (*rows)[a]->values;
    nc.put(v, columns.data());  // column-major (params × anchors) = row-major (anchors × params)
  }
  std::vector<std::string> names, counts;
  for (const NamedVector* v : other) {
    const std::string name = "cl_" + v->name;
    if (!v->counts.empty()) {
      const std::vector<long long> values(v->counts.begin(), v->counts.end());
      const int dim = nc.dim(name + "_length", values.size());
      nc.put(nc.var(name, NC_INT64, {dim}, "continual-learning method state (counts): " + v->name), values.data());
      counts.push_back(v->name);
      continue;
    }
    const int dim =
        v->values.size() == params ? axis : nc.dim(name + "_length", static_cast<std::size_t>(v->values.size()));
    nc.put(nc.var(name, NC_FLOAT, {dim}, "continual-learning method state: " + v->name), v->values.data());
    names.push_back(v->name);
  }
  nc.text("method_state", join(names, ","));
  nc.text("method_counts", join(counts, ","));
}

void read_method_state(const Reader& in, Checkpoint& c) {
  const auto n = static_cast<std::size_t>(c.parameters.size());
  const std::vector<double> fisher = in.doubles("fisher"), anchor = in.doubles("anchor");
  if (fisher.size() != anchor.size() || fisher.size() % n != 0) in.fail("fisher/anchor sizes");
  for (std::size_t offset = 0; offset < fisher.size(); offset += n) {
    c.method_state.push_back({kEwcFisherName, to_floats(fisher.data() + offset, n)});
    c.method_state.push_back({kEwcAnchorName, to_floats(anchor.data() + offset, n)});
  }
  // Before method_counts, a method's counts (its *_layout entries) were float vectors among the others.
  const bool counts_apart = in.has_text_attribute("method_counts");
  for (const auto& name : split_names(in.optional_text("method_state"))) {
    const std::vector<double> values = in.doubles("cl_" + name);
    if (!counts_apart && name.ends_with("_layout")) {
      c.method_state.push_back(NamedVector::of_counts(name, {values.begin(), values.end()}));
    } else {
      c.method_state.push_back({name, to_floats(values.data(), values.size())});
    }
  }
  for (const auto& name : split_names(in.optional_text("method_counts"))) {
    const std::vector<long long> values = in.int64s("cl_" + name);
    c.method_state.push_back(NamedVector::of_counts(name, {values.begin(), values.end()}));
  }
}

// Each regime's feature standardization (mean and standard deviation; T_c's with the fifth feature).
void write_standardization(Writer& nc, const Checkpoint& c) {
  const std::size_t count = c.regime_names.size();
  const int regimes = nc.dim("regime", count);
  const int features = nc.dim("feature", kFeatureCount);
  nc.text("regimes", join(c.regime_names, ","));
  std::vector<double> mean, std, cold_mean, cold_std;
  for (const Standardization& s : c.standardization) {
    mean.insert(mean.end(), s.mean.begin(), s.mean.end());
    std.insert(std.end(), s.std.begin(), s.std.end());
    cold_mean.push_back(s.cold_mean);
    cold_std.push_back(s.cold_std);
  }
  const int v_mean =
      nc.var("standardization_mean", NC_DOUBLE, {regimes, features}, "feature means (mean, std, min, max)");
  const int v_std = nc.var("standardization_std", NC_DOUBLE, {regimes, features}, "feature standard deviations");
  if (count > 0) nc.put(v_mean, mean.data()), nc.put(v_std, std.data());
  if (c.observation_size <= static_cast<int>(kFeatureCount)) return;
  const int v_cold_mean = nc.var("standardization_cold_mean", NC_DOUBLE, {regimes},
                                 "mean of the observed deep-water T_c (features.cold_water)");
  const int v_cold_std =
      nc.var("standardization_cold_std", NC_DOUBLE, {regimes}, "standard deviation of the observed T_c");
  if (count > 0) nc.put(v_cold_mean, cold_mean.data()), nc.put(v_cold_std, cold_std.data());
}

void read_standardization(const Reader& in, Checkpoint& c) {
  c.regime_names = split_names(in.text("regimes"));
  const std::size_t count = c.regime_names.size();
  const std::vector<double> mean = in.doubles("standardization_mean"), std = in.doubles("standardization_std");
  if (mean.size() != count * kFeatureCount || std.size() != mean.size()) in.fail("standardization sizes");
  const bool cold_feature = c.observation_size > static_cast<int>(kFeatureCount);
  std::vector<double> cold_mean(count), cold_std(count);
  if (cold_feature) {
    cold_mean = in.doubles("standardization_cold_mean");
    cold_std = in.doubles("standardization_cold_std");
    if (cold_mean.size() != count || cold_std.size() != count) in.fail("cold-water standardization sizes");
  }
  for (std::size_t r = 0; r < count; ++r) {
    Standardization s;
    std::copy_n(mean.begin() + static_cast<std::ptrdiff_t>(r * kFeatureCount), kFeatureCount, s.mean.begin());
    std::copy_n(std.begin() + static_cast<std::ptrdiff_t>(r * kFeatureCount), kFeatureCount, s.std.begin());
    if (cold_feature) s.cold_mean = cold_mean[r], s.cold_std = cold_std[r];
    c.standardization.push_back(s);
  }
}

// The run so far: the training order, R after each task, the plant's output beside it, the
// learning curve, every update's diagnostics and the step counters (what --resume continues).
void write_history(Writer& nc, const Checkpoint& c) {
  nc.text("task_order", join(c.task_order, ","));
  nc.integer("run_steps", c.history.run_steps);
  nc.integer("last_eval", c.history.last_eval);
  if (c.task_steps > 0) nc.integer("within_task_steps", c.task_steps);
  const int regimes = nc.dim("regime", c.regime_names.size());
  const int trained = nc.dim("trained", c.history.rewards.size());
  std::vector<double> rewards;
  for (const auto& row : c.history.rewards) rewards.insert(rewards.end(), row.begin(), row.end());
  const int v_rewards =
      nc.var("rewards", NC_DOUBLE, {trained, regimes}, "R[j][k]: mean eval reward on regime k after task j");
  if (!rewards.empty()) nc.put(v_rewards, rewards.data());
  const int points = nc.dim("curve_point", c.history.curve.size());
  std::vector<int> curve_task;
  std::vector<long long> curve_step;
  std::vector<double> curve_reward;
  for (const auto& point : c.history.curve) {
    curve_task.push_back(static_cast<int>(point.task));
    curve_step.push_back(point.step);
    curve_reward.insert(curve_reward.end(), point.rewards.begin(), point.rewards.end());
  }
  const int v_task = nc.var("curve_task", NC_INT, {points}, "learning curve: task index in training order");
  const int v_step = nc.var("curve_step", NC_INT64, {points}, "learning curve: env steps of the run");
  const int v_reward =
      nc.var("curve_reward", NC_DOUBLE, {points, regimes}, "learning curve: mean eval reward per regime");
  if (!c.history.curve.empty())
    nc.put(v_task, curve_task.data()), nc.put(v_step, curve_step.data()), nc.put(v_reward, curve_reward.data());
  if (!c.history.updates.empty()) {
    const int updates = nc.dim("update", c.history.updates.size());
    std::vector<int> task;
    std::vector<long long> step;
    std::vector<double> stats;
    for (const UpdateRecord& r : c.history.updates) {
      task.push_back(static_cast<int>(r.task));
      step.push_back(r.step);
      stats.insert(stats.end(), r.values.begin(), r.values.end());
    }
    nc.put(nc.var("update_task", NC_INT, {updates}, "update: task index in training order"), task.data());
    nc.put(nc.var("update_step", NC_INT64, {updates}, "update: env steps of the run"), step.data());
    const auto names = update_quantity_names(c.learner, static_cast<std::size_t>(c.action_size));
    const int v_stats = nc.var("update_stats", NC_DOUBLE, {updates, nc.dim("update_quantity", names.size())},
                               "the learner's update diagnostics, the columns of train_stats.csv after step");
    nc.text(v_stats, "quantities", join(names, ","));
    nc.put(v_stats, stats.data());
  }
  if (!c.history.plant.empty()) {
    std::vector<double> plant;
    for (const auto& row : c.history.plant) {
      for (const PlantMeans& m : row) plant.insert(plant.end(), m.begin(), m.end());
    }
    const int v_plant =
        nc.var("plant", NC_DOUBLE, {trained, regimes, nc.dim("plant_quantity", c.plant_quantities.size())},
               "the plant's output after task j on regime k: its reported quantities");
    nc.text(v_plant, "quantities", join(c.plant_quantities, ","));
    nc.put(v_plant, plant.data());
  }
}

// R rows and the plant's output after each task (regimes × tasks trained).
void read_results(const Reader& in, Checkpoint& c) {
  const std::size_t regimes = c.regime_names.size();
  const std::vector<double> rewards = in.doubles("rewards");
  // Within a task, R has the rows of the tasks before it.
  const std::size_t trained = c.task_order.size() - (c.task_steps > 0 ? 1 : 0);
  if (regimes == 0 || rewards.size() != trained * regimes || c.task_index < 0 ||
      c.task_order.size() != static_cast<std::size_t>(c.task_index) + 1) {
    in.fail("rewards/task_order sizes");
  }
  for (std::size_t j = 0; j < trained; ++j) {
    c.history.rewards.emplace_back(rewards.begin() + static_cast<std::ptrdiff_t>(j * regimes),
                                   rewards.begin() + static_cast<std::ptrdiff_t>((j + 1) * regimes));
  }
  if (!in.has_variable("plant")) return;
  const std::vector<double> plant = in.doubles("plant");
  const std::size_t rows = trained * regimes;
  if (rows == 0) return;
  const std::size_t quantities = plant.size() / rows;
  if (quantities == 0 || plant.size() != rows * quantities) in.fail("plant sizes");
  for (std::size_t j = 0; j < trained; ++j) {
    c.history.plant.emplace_back();
    for (std::size_t k = 0; k < regimes; ++k) {
      const auto first = plant.begin() + static_cast<std::ptrdiff_t>((j * regimes + k) * quantities);
      c.history.plant.back().emplace_back(first, first + static_cast<std::ptrdiff_t>(quantities));
    }
  }
}

void read_learning_curve(const Reader& in, Checkpoint& c) {
  const std::size_t regimes = c.regime_names.size();
  const std::vector<double> task = in.doubles("curve_task"), step = in.doubles("curve_step");
  const std::vector<double> reward = in.doubles("curve_reward");
  if (task.size() != step.size() || reward.size() != task.size() * regimes) in.fail("learning curve sizes");
  for (std::size_t p = 0; p < task.size(); ++p) {
    if (!(task[p] >= 0 && task[p] < static_cast<double>(c.task_order.size()))) in.fail("learning curve task index");
    c.history.curve.push_back({static_cast<std::size_t>(task[p]), static_cast<long>(step[p]),
                               std::vector<double>(reward.begin() + static_cast<std::ptrdiff_t>(p * regimes),
                                                   reward.begin() + static_cast<std::ptrdiff_t>((p + 1) * regimes))});
  }
}

void read_update_stats(const Reader& in, Checkpoint& c) {
  if (!in.has_variable("update_stats")) return;
  const std::vector<double> task = in.doubles("update_task"), step = in.doubles("update_step");
  const std::vector<double> stats = in.doubles("update_stats");
  const auto actions = static_cast<std::size_t>(c.action_size);
  const std::size_t quantities = update_quantity_names(c.learner, actions).size();
  if (task.size() != step.size() || stats.size() != task.size() * quantities) in.fail("update diagnostics sizes");
  for (std::size_t u = 0; u < task.size(); ++u) {
    if (!(task[u] >= 0 && task[u] < static_cast<double>(c.task_order.size()))) in.fail("update task index");
    const auto first = stats.begin() + static_cast<std::ptrdiff_t>(u * quantities);
    c.history.updates.push_back({static_cast<std::size_t>(task[u]), static_cast<long>(step[u]),
                                 std::vector<double>(first, first + static_cast<std::ptrdiff_t>(quantities))});
  }
}

void read_history(const Reader& in, Checkpoint& c) {
  c.task_order = split_names(in.text("task_order"));
  c.history.run_steps = static_cast<long>(in.integer("run_steps"));
  c.history.last_eval = static_cast<long>(in.integer("last_eval"));
  if (in.has_attribute("within_task_steps")) c.task_steps = static_cast<long>(in.integer("within_task_steps"));
  if (c.task_steps < 0) in.fail("within_task_steps");
  read_results(in, c);
  read_learning_curve(in, c);
  read_update_stats(in, c);
}

// The training stream and the consolidation schedule, as their own state() text. A variable,
// not an attribute: the detector's windows can outgrow an HDF5 attribute.
void write_protocol_state(Writer& nc, const Checkpoint& c) {
  if (c.protocol_state.empty()) return;
  const int v = nc.var("protocol_state", NC_CHAR, {nc.dim("protocol_state_length", c.protocol_state.size())},
                       "training stream and consolidation schedule (docs/checkpoints.md), for --resume");
  nc.put(v, c.protocol_state.data());
}

void read_protocol_state(const Reader& in, Checkpoint& c) {
  c.protocol_state = in.optional_text_variable("protocol_state");
}

std::string netcdf_bytes(const std::string& path, const Checkpoint& c) {
  Writer nc(path);
  write_identity(nc, c);
  write_agent(nc, c);
  write_learner_state(nc, c);
  write_method_state(nc, c);
  write_standardization(nc, c);
  write_history(nc, c);
  write_protocol_state(nc, c);
  return nc.close();
}

}  // namespace

void write_checkpoint(const std::filesystem::path& path, const Checkpoint& c) {
  write_file_atomically(path, netcdf_bytes(path.string(), c));
}

std::filesystem::path CheckpointWriter::write(const Checkpoint& c) {
  const auto dir = directory_ / run_directory_name({c.method, c.lambda, c.seed});
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) {
    std::filesystem::create_directories(dir, ec);
    if (ec) throw RunError("cannot create " + dir.string() + ": " + ec.message());
    sync_directory(directory_);  // the run's folder: its checkpoints' own syncs do not write it
  }
  const auto within = dir / kWithinTaskCheckpointName;
  auto path = c.task_steps > 0 ? within : dir / checkpoint_file_name(c.trained_through, c.cycle);
  std::string bytes;
  {
    // Only the netCDF calls are serialized; the write and its fsync run beside other runs.
    const std::lock_guard<std::mutex> lock(mutex_);
    bytes = netcdf_bytes(path.string(), c);
  }
  write_file_atomically(path, bytes);
  // The task's end supersedes the checkpoint within it (a stale one is also told apart on resume).
  if (c.task_steps == 0) std::filesystem::remove(within, ec);
  return path;
}

Checkpoint read_checkpoint(const std::filesystem::path& path) {
  const CheckpointFileReader in(path);
  Checkpoint c;
  read_identity(in, c, path);
  read_agent(in, c);
  read_learner_state(in, c);
  read_method_state(in, c);
  read_standardization(in, c);
  read_history(in, c);
  read_protocol_state(in, c);
  return c;
}

ResumePoint resume_point(const Checkpoint& c, const RunSpec& spec, const std::vector<std::size_t>& tasks,
                         const ExperimentData& data, const std::string& origin) {
  if (c.method != spec.method || c.lambda != spec.lambda || c.seed != spec.seed) {
    throw InputError(origin + ": a checkpoint of another run (" + RunSpec{c.method, c.lambda, c.seed}.label() + ")");
  }
  bool same_order = c.task_order.size() <= tasks.size() && c.regime_names.size() == data.regimes.size();
  for (std::size_t j = 0; same_order && j < c.task_order.size(); ++j) {
    same_order = c.task_order[j] == data.regimes[tasks[j]].config.name;
  }
  for (std::size_t k = 0; same_order && k < c.regime_names.size(); ++k) {
    same_order = c.regime_names[k] == data.regimes[k].config.name;
  }
  if (!same_order) {
    throw InputError(origin + ": trained on " + join(c.task_order, ",") +
                     ", which does not begin the task order of this run; resume with the same --tasks");
  }
  ResumePoint point;
  point.history = c.history;
  point.history.spec = spec;
  point.history.tasks = tasks;
  point.protocol_state = c.protocol_state;
  point.task_steps = c.task_steps;
  point.restore = [c, origin](Learner& agent, MethodHooks* hooks) {
    if (agent.kind() != c.learner || agent.parameters().size() != c.parameters.size()) {
      throw InputError(origin + ": checkpoint network does not match the config's");
    }
    agent.parameters() = c.parameters;
    try {
      agent.restore(c.learner_state);
    } catch (const std::invalid_argument& e) {
      throw InputError(origin + ": " + e.what());
    }
    if (hooks != nullptr) hooks->restore(c.method_state);
  };
  return point;
}

}  // namespace otec
