#include "core/experiment/protocol.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "core/cl/wasserstein.hpp"
#include "core/common/errors.hpp"
#include "core/common/format.hpp"
#include "core/experiment/method_table.hpp"
#include "core/experiment/task_strategy.hpp"
#include "core/rl/ppo_agent.hpp"
#include "core/rl/sac_agent.hpp"

namespace otec {

std::size_t ExperimentData::index_of(const std::string& regime) const {
  std::vector<std::string> names;
  for (std::size_t k = 0; k < regimes.size(); ++k) {
    if (regimes[k].config.name == regime) return k;
    names.push_back(regimes[k].config.name);
  }
  throw InputError("no regime '" + regime + "' (have: " + join(names, ", ") + ")");
}

PipelineConfig plant_pipeline(const Config& config) {
  PipelineConfig pipeline = config.pipeline;
  const PlantInfo& plant = plant_of(config.env);
  pipeline.deep_water = plant.needs_deep_water;  // a physical plant needs the real cold water
  if (plant.intake_depths != nullptr) {
    const auto [warm, cold] = plant.intake_depths(config.env);
    pipeline.warm_intake_depth = warm;
    pipeline.data.cold_water.depth = cold;
    pipeline.warm_depth_key = plant.section + ".warm_intake_depth";
    pipeline.cold_depth_key = plant.section + ".cold_intake_depth";
  }
  return pipeline;
}

ExperimentData prepare_experiment(const Config& config) {
  ExperimentData data;
  data.regimes = build_regimes(plant_pipeline(config));
  for (const auto& regime : data.regimes) {
    const bool cold_feature = config.pipeline.features.cold_water;
    data.train.push_back(make_split(regime, Split::train, cold_feature));
    data.eval.push_back(make_split(regime, Split::eval, cold_feature));
    for (const RegimeSplit* split : {&data.train.back(), &data.eval.back()}) {
      const bool finite = split->observations.allFinite() && std::all_of(split->dt_hat.begin(), split->dt_hat.end(),
                                                                         [](double v) { return std::isfinite(v); });
      if (!finite) {
        throw InputError("regime " + regime.config.name +
                         ": non-finite features after standardization (check the SST values and delta_t_scale)");
      }
    }
    if (config.nonstationary()) {
      data.sample_oracle.push_back(oracle_rewards(data.train.back(), config.env));
      data.sample_random.push_back(random_rewards(data.train.back(), config.env));
      data.oracle_train.push_back(mean_of(data.sample_oracle.back()));
    } else {
      data.oracle_train.push_back(mean_oracle_reward(data.train.back(), config.env));
    }
    data.oracle_eval.push_back(mean_oracle_reward(data.eval.back(), config.env));
    data.random_eval.push_back(mean_random_reward(data.eval.back(), config.env));
    if (plant_of(config.env).physical()) data.oracle_net_kw.push_back(mean_oracle_net_kw(data.eval.back(), config.env));
  }
  data.protocol = protocol_of(config);
  return data;
}

ExperimentData::Protocol protocol_of(const Config& config) {
  const long n = config.ppo.n_steps;
  ExperimentData::Protocol p;
  p.nonstationary = config.nonstationary();
  p.passes = config.experiment.passes();
  p.steps_per_task = (config.experiment.timesteps_per_task + n - 1) / n * n;
  p.transition_steps = config.experiment.gradual() ? config.experiment.transition_steps : 0;
  p.detects = config.cl.detected();
  p.train_stats = config.experiment.train_stats;
  p.plant = &plant_of(config.env);
  return p;
}

std::vector<double> boundary_distances(const Config& config, const ExperimentData& data,
                                       const std::vector<std::size_t>& tasks) {
  std::vector<double> distances;
  if (!config.cl.shift_schedule() || !config.cl.at_boundaries()) return distances;
  for (std::size_t j = 0; j + 1 < tasks.size(); ++j) {
    distances.push_back(wasserstein_1d(data.train[tasks[j]].dt_hat, data.train[tasks[j + 1]].dt_hat));
  }
  return distances;
}

std::vector<std::size_t> training_order(const Config& config, const std::vector<std::size_t>& tasks) {
  std::vector<std::size_t> order;
  for (int c = 0; c < config.experiment.passes(); ++c) order.insert(order.end(), tasks.begin(), tasks.end());
  return order;
}

std::string RunSpec::label() const {
  const std::string tail = order > 0 ? " order " + std::to_string(order + 1) : std::string();
  if (!has_strength(method)) return method + " seed " + std::to_string(seed) + tail;
  return method + " λ=" + format_double(lambda) + " seed " + std::to_string(seed) + tail;
}

const char* run_status_name(RunStatus status) {
  switch (status) {
    case RunStatus::complete:
      return "complete";
    case RunStatus::failed:
      return "failed";
    case RunStatus::interrupted:
      return "interrupted";
  }
  return "unknown";
}

namespace {

Eigen::MatrixXf regime_actions(const Learner& agent, const ExperimentData& data, std::size_t regime,
                               const TaskMasks& masks) {
  const Eigen::MatrixXf& observations = data.eval[regime].observations;
  if (masks.method == nullptr || !masks.method->task_aware() || masks.tasks == nullptr) {
    return agent.deterministic_actions(observations);
  }
  for (std::size_t j = std::min(masks.current + 1, masks.tasks->size()); j-- > 0;) {
    if ((*masks.tasks)[j] != regime) continue;
    if (j == masks.current) break;
    return agent.deterministic_actions(observations, masks.method->task_parameters(j, agent.parameters()));
  }
  return agent.deterministic_actions(observations);
}

}  // namespace

std::vector<double> evaluate_all(const Learner& agent, const ExperimentData& data, const EnvConfig& env,
                                 const TaskMasks& masks) {
  std::vector<double> rewards;
  rewards.reserve(data.eval.size());
  for (std::size_t k = 0; k < data.eval.size(); ++k) {
    const double r = mean_reward(data.eval[k], regime_actions(agent, data, k, masks), env);
    if (!std::isfinite(r)) {
      throw NumericalError("non-finite evaluation reward on " + data.regimes[k].config.name);
    }
    rewards.push_back(r);
  }
  return rewards;
}

std::vector<PlantMeans> evaluate_plant_all(const Learner& agent, const ExperimentData& data, const EnvConfig& env,
                                           const TaskMasks& masks) {
  std::vector<PlantMeans> out;
  out.reserve(data.eval.size());
  for (std::size_t k = 0; k < data.eval.size(); ++k) {
    out.push_back(mean_plant_output(data.eval[k], regime_actions(agent, data, k, masks), env));
  }
  return out;
}

double normalized_score(double reward, double oracle, double random) {
  const double span = oracle - random;
  return span != 0.0 ? (reward - random) / span : 0.0;
}

namespace {

// What a checkpoint keeps of a run's stream beyond the agent and the hooks, one line each.
std::string protocol_state(const RegimeStream& stream, const ConsolidationSchedule* schedule, const Learner& agent,
                           const StreamTotals& online) {
  char totals[160];
  std::snprintf(totals, sizeof totals, "%ld %a %a %a", online.steps, online.reward, online.oracle, online.random);
  return "stream " + stream.state() + "\nepisode_start " + (agent.cursor().episode_start ? "1" : "0") + "\nonline " +
         totals + "\nschedule " + (schedule != nullptr ? schedule->state() : "") + "\n";
}

void restore_protocol_state(const std::string& text, RegimeStream& stream, ConsolidationSchedule* schedule,
                            Learner& agent, StreamTotals& online) {
  std::istringstream in(text);
  std::string line;
  bool episode_start = true;
  while (std::getline(in, line)) {
    const auto space = line.find(' ');
    const std::string key = line.substr(0, space), value = space == std::string::npos ? "" : line.substr(space + 1);
    if (key == "stream") stream.restore(value);
    if (key == "episode_start") episode_start = value == "1";
    if (key == "online") {
      std::istringstream fields(value);
      std::string reward, oracle, random;
      if (!(fields >> online.steps >> reward >> oracle >> random)) throw std::invalid_argument("damaged online totals");
      online.reward = std::strtod(reward.c_str(), nullptr);
      online.oracle = std::strtod(oracle.c_str(), nullptr);
      online.random = std::strtod(random.c_str(), nullptr);
    }
    if (key == "schedule" && schedule != nullptr && !value.empty()) schedule->restore(value);
  }
  agent.set_cursor({stream.observation(), episode_start});
}

// A resumed run's results so far, with the agent, the hooks, the stream and the schedule
// put back as they were after its last completed task.
RunResult resume_run(const ResumePoint& resume, const RunSpec& spec, std::size_t task_count, RegimeStream& stream,
                     ConsolidationSchedule* schedule, Learner& agent, MethodHooks* hooks) {
  RunResult result = resume.history;
  resume.restore(agent, hooks);
  if (!resume.protocol_state.empty()) {
    try {
      restore_protocol_state(resume.protocol_state, stream, schedule, agent, result.online);
    } catch (const std::invalid_argument& e) {
      throw InputError(spec.label() + ": checkpoint protocol state: " + e.what());
    }
  }
  if (schedule != nullptr) {
    result.consolidations = schedule->events();
    hooks->set_strength(schedule->strength());
    hooks->resume(
        {agent.policy_view(), agent.parameters(), result.rewards.size(), task_count, agent.transition_loss()});
  }
  return result;
}

// The samples the stream served since the last call, the first at run step `before` + 1: into
// the online totals (when the references per sample exist) and the schedule's detector.
void take_served(RegimeStream& stream, const ExperimentData& data, long before, ConsolidationSchedule* schedule,
                 StreamTotals& online) {
  const bool references = !data.sample_oracle.empty();
  long step = before;
  for (const ServedSample& s : stream.log()) {
    ++step;
    if (references) {
      online.reward += s.reward;
      online.oracle += data.sample_oracle[s.regime][s.sample];
      online.random += data.sample_random[s.regime][s.sample];
    }
    if (schedule != nullptr) {
      const RegimeSplit& split = data.train[s.regime];
      schedule->observe(step, split.warm[s.sample], split.dt_hat[s.sample]);
    }
  }
  online.steps += static_cast<long>(stream.log().size());
  stream.clear_log();
}

// The update just made (PPO's rollout, for the methods that sample the whole task), then the
// parameters for the methods that hold some fixed (PackNet's pruning happens at an update's end).
void after_update(MethodHooks& hooks, Learner& agent, long env_steps) {
  hooks.after_update({env_steps, agent.last_rollout()});
  hooks.constrain(agent.parameters());
}

}  // namespace

std::unique_ptr<Learner> make_learner(LearnerKind kind, int observation_size, int action_size, const Config& config,
                                      int seed) {
  const auto s = static_cast<std::uint64_t>(seed);
  if (kind == LearnerKind::sac)
    return std::make_unique<SacAgent>(observation_size, action_size, config.network, config.sac, s);
  return std::make_unique<PpoAgent>(observation_size, action_size, config.network, config.ppo, s);
}

namespace {

// A run's learner before any training: its method's base algorithm, the config's observation,
// the plant's controls, the seed.
std::unique_ptr<Learner> run_learner(const Config& config, const RunSpec& spec) {
  return make_learner(method_info(spec.method).learner, static_cast<int>(observation_size(config.pipeline.features)),
                      static_cast<int>(plant_of(config.env).action_count()), config, spec.seed);
}

// When a run writes a checkpoint within a task: at the first update boundary past every
// experiment.checkpoint_every env steps of the run, unless the task ends there.
class WithinTaskCheckpoints {
 public:
  WithinTaskCheckpoints(long every, long run_steps) : every_(every), at_(next(run_steps)) {}
  bool due(long run_steps, long task_steps, long steps_per_task) {
    if (every_ <= 0 || run_steps < at_ || task_steps >= steps_per_task) return false;
    at_ = next(run_steps);
    return true;
  }

 private:
  long next(long run_steps) const { return every_ > 0 ? (run_steps / every_ + 1) * every_ : 0; }
  long every_, at_;
};

// Algorithm 1, lines 16–17: the Fisher on the task's sample (the final rollout in the paper's
// cl.task_sample), then θ* ← θ; the schedule's λ from here on.
void consolidate_method(Learner& learner, MethodHooks& hooks, ConsolidationSchedule& schedule, RunResult& result,
                        std::size_t j) {
  static const Eigen::MatrixXf kNoStates;  // a learner without rollouts (SAC)
  const RolloutBuffer* rollout = learner.last_rollout();
  hooks.constrain(learner.parameters());
  hooks.end_task({learner.policy_view(), learner.parameters(), rollout != nullptr ? rollout->observations : kNoStates,
                  learner.method_rng(), rollout, learner.replay_buffer()});
  hooks.set_strength(schedule.consolidate(result.run_steps, j));
  result.consolidations.push_back(schedule.events().back());
}

// Why a run failed: run, task, env steps and what was not finite.
std::string failure_message(const RunSpec& spec, const ExperimentData& data, const std::vector<std::size_t>& tasks,
                            std::size_t j, long task_steps, long update_steps, const std::string& what) {
  return spec.label() + ": task " + data.regimes[tasks[j]].config.name + " (" + std::to_string(j + 1) + " of " +
         std::to_string(tasks.size()) + "), env steps " + std::to_string(task_steps + 1) + "-" +
         std::to_string(task_steps + update_steps) + " of the task: " + what;
}

}  // namespace

RunResult run_protocol(const Config& config, const ExperimentData& data, const RunSpec& spec,
                       const std::vector<std::size_t>& tasks, MethodHooks* hooks, const RunObserver& observer,
                       const ResumePoint* resume) {
  RunResult result;
  const auto fresh_agent = [&] { return run_learner(config, spec); };
  const ExperimentData::Protocol plan = protocol_of(config);
  RegimeStream stream(data.train, config.env, {tasks, plan.steps_per_task, plan.transition_steps},
                      Rng(static_cast<std::uint64_t>(spec.seed), kMixingStream));
  std::optional<ConsolidationSchedule> schedule;
  if (hooks != nullptr) schedule.emplace(config.cl, spec.lambda, boundary_distances(config, data, tasks));
  std::unique_ptr<Learner> owner = fresh_agent();
  if (resume != nullptr)
    result = resume_run(*resume, spec, tasks.size(), stream, schedule ? &*schedule : nullptr, *owner, hooks);
  result.spec = spec;
  result.tasks = tasks;
  const long interval = config.experiment.eval_interval > 0 ? config.experiment.eval_interval : config.ppo.n_steps;
  std::size_t j = result.rewards.size();
  long task_steps = 0;
  long resumed_steps = resume != nullptr ? resume->task_steps : 0;  // of task j, by a checkpoint within it
  const std::unique_ptr<TaskStrategy> strategy = method_info(spec.method).strategy(config, data, tasks, j);
  WithinTaskCheckpoints within(strategy->uses_stream() ? config.experiment.checkpoint_every : 0, result.run_steps);
  const auto consolidate = [&](Learner& agent) { consolidate_method(agent, *hooks, *schedule, result, j); };
  try {
    for (; j < tasks.size(); ++j) {
      if (observer.stop_requested()) throw RunInterrupted();
      const long done_before = resumed_steps;  // > 0: the run resumes within this task
      resumed_steps = 0;
      task_steps = done_before;
      if (done_before == 0 && strategy->fresh_agent(j)) owner = fresh_agent();
      Learner& agent = *owner;
      const bool boundaries = config.cl.at_boundaries();
      const TaskMasks masks{hooks, &tasks, j};
      if (hooks != nullptr && done_before == 0 && (boundaries || result.run_steps == 0)) {
        hooks->start_task({agent.policy_view(), agent.parameters(), j, tasks.size(), agent.transition_loss()});
      }
      const auto after_rollout = [&](long done) {
        const long before = result.run_steps, update_steps = done - task_steps;
        result.run_steps += update_steps;
        task_steps = done;
        take_served(stream, data, before, schedule ? &*schedule : nullptr, result.online);
        if (hooks != nullptr) after_update(*hooks, agent, update_steps);
        if (config.experiment.train_stats) {
          const double penalty = hooks != nullptr ? hooks->penalty(agent.parameters()) : 0.0;
          result.updates.push_back({j, result.run_steps, agent.update_quantities(penalty)});
        }
        if (result.run_steps - result.last_eval >= interval) {
          result.curve.push_back({j, result.run_steps, evaluate_all(agent, data, config.env, masks)});
          result.last_eval = result.run_steps;
        }
        if (schedule && hooks != nullptr && !boundaries && schedule->due(result.run_steps)) {
          consolidate(agent);
          hooks->start_task({agent.policy_view(), agent.parameters(), j, tasks.size(), agent.transition_loss()});
        }
        if (within.due(result.run_steps, task_steps, plan.steps_per_task) && observer.task_progress) {
          static const std::vector<double> kNoRewards;
          observer.task_progress({spec, j, data.regimes[tasks[j]].config.name, task_steps, kNoRewards, agent, hooks,
                                  result, protocol_state(stream, schedule ? &*schedule : nullptr, agent, result.online),
                                  true});
        }
        if (observer.stop_requested()) throw RunInterrupted();
      };
      strategy->train_task(agent, j, stream, hooks, after_rollout, done_before);
      if (schedule && boundaries) consolidate(agent);
      result.rewards.push_back(evaluate_all(agent, data, config.env, masks));
      if (plant_of(config.env).physical()) result.plant.push_back(evaluate_plant_all(agent, data, config.env, masks));
      if (observer.task_done) {
        observer.task_done(
            {spec, j, data.regimes[tasks[j]].config.name, task_steps, result.rewards.back(), agent, hooks, result,
             strategy->uses_stream() ? protocol_state(stream, schedule ? &*schedule : nullptr, agent, result.online)
                                     : ""});
      }
    }
  } catch (const NumericalError& e) {
    result.status = RunStatus::failed;
    result.error = failure_message(spec, data, tasks, j, task_steps, owner->update_steps(), e.what());
  } catch (const RunInterrupted&) {
    result.status = RunStatus::interrupted;
  }
  return result;
}

}  // namespace otec
