#include "core/experiment/checkpoint_eval.hpp"

#include <algorithm>
#include <map>
#include <tuple>

#include "core/common/errors.hpp"
#include "core/common/format.hpp"
#include "core/experiment/method_table.hpp"

namespace otec {
namespace {

std::string describe_network(const NetworkConfig& n) {
  std::vector<std::string> widths;
  for (int w : n.hidden) widths.push_back(std::to_string(w));
  return join(widths, "x") + " " + n.activation + (n.squashed() ? " " + n.distribution : std::string());
}

}  // namespace

std::vector<Checkpoint> load_checkpoints(const std::filesystem::path& directory, bool all) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(directory, ec)) throw InputError("--checkpoints " + directory.string() + ": not a directory");
  std::vector<Checkpoint> found;
  for (const auto& entry : fs::recursive_directory_iterator(directory)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.rfind("after_", 0) == 0 && entry.path().extension() == ".nc") {
      found.push_back(read_checkpoint(entry.path()));
    }
  }
  if (found.empty()) throw InputError("--checkpoints " + directory.string() + ": holds no after_<task>.nc checkpoint");
  auto key = [](const Checkpoint& c) { return std::make_tuple(c.method, c.lambda, c.seed, c.task_index); };
  std::sort(found.begin(), found.end(), [&key](const Checkpoint& a, const Checkpoint& b) { return key(a) < key(b); });
  if (all) return found;
  std::vector<Checkpoint> last;
  for (auto& c : found) {
    if (!last.empty() && last.back().method == c.method && last.back().lambda == c.lambda &&
        last.back().seed == c.seed) {
      last.back() = std::move(c);
    } else {
      last.push_back(std::move(c));
    }
  }
  return last;
}

std::vector<double> evaluate_checkpoint(const Checkpoint& checkpoint, const Config& config, const ExperimentData& data,
                                        const std::string& origin, std::vector<PlantMeans>* plant) {
  if (checkpoint.network.hidden != config.network.hidden ||
      checkpoint.network.activation != config.network.activation ||
      checkpoint.network.distribution != config.network.distribution) {
    throw InputError(origin + ": checkpoint network " + describe_network(checkpoint.network) +
                     " does not match the config's network " + describe_network(config.network));
  }
  const auto observed = static_cast<int>(observation_size(config.pipeline.features));
  if (checkpoint.observation_size != observed) {
    throw InputError(origin + ": checkpoint observes " + std::to_string(checkpoint.observation_size) +
                     " features, the config " + std::to_string(observed) + " (features.cold_water)");
  }
  const auto controls = static_cast<int>(plant_of(config.env).action_count());
  if (checkpoint.action_size != controls) {
    throw InputError(origin + ": checkpoint acts on " + std::to_string(checkpoint.action_size) +
                     " controls, the config's env.plant " + config.env.plant + " has " + std::to_string(controls));
  }
  const std::unique_ptr<Learner> owner =
      make_learner(checkpoint.learner, checkpoint.observation_size, checkpoint.action_size, config, checkpoint.seed);
  Learner& agent = *owner;
  if (agent.parameters().size() != checkpoint.parameters.size()) {
    throw InputError(origin + ": checkpoint parameters do not fit the config's " + learner_name(checkpoint.learner) +
                     " network");
  }
  agent.parameters() = checkpoint.parameters;
  // A task-aware method (PackNet) evaluates each regime with its task's parameters, from its state.
  std::unique_ptr<MethodHooks> method =
      make_method_hooks({checkpoint.method, checkpoint.lambda, checkpoint.seed}, config);
  std::vector<std::size_t> tasks;
  if (method != nullptr && method->task_aware()) {
    method->restore(checkpoint.method_state);
    for (const std::string& name : checkpoint.task_order) tasks.push_back(data.index_of(name));
    method->resume({agent.policy_view(), agent.parameters(), tasks.size(), tasks.size(), agent.transition_loss()});
  } else {
    method.reset();
  }
  const TaskMasks masks{method.get(), &tasks, static_cast<std::size_t>(checkpoint.task_index)};
  if (plant != nullptr && plant_of(config.env).physical()) *plant = evaluate_plant_all(agent, data, config.env, masks);
  return evaluate_all(agent, data, config.env, masks);
}

}  // namespace otec
