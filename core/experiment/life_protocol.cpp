#include "core/experiment/life_protocol.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/common/errors.hpp"
#include "core/control/life_controllers.hpp"
#include "core/experiment/life_setup.hpp"
#include "core/experiment/method_table.hpp"
#include "core/rl/method_hooks.hpp"
#include "core/rl/ppo_agent.hpp"

namespace otec {

LifeData life_layout(const Config& config) {
  LifeData data;
  data.per_site = !config.life.sites.empty();
  for (const LifeTaskConfig& t : config.life.tasks) {
    data.conditions.push_back({t.chlorinated, t.sensor_fault});
    data.names.push_back(t.name);
    std::size_t site = 0;
    for (std::size_t i = 0; i < config.life.sites.size(); ++i) {
      if (config.life.sites[i].name == t.site) site = i;
    }
    data.site_of.push_back(site);
  }
  const auto index_of = [&data](const std::string& name) {
    return static_cast<std::size_t>(std::find(data.names.begin(), data.names.end(), name) - data.names.begin());
  };
  for (const TaskOrderConfig& order : config.life.orders) {
    data.order_names.push_back(order.name);
    std::vector<std::size_t> tasks;
    for (const std::string& name : order.tasks) tasks.push_back(index_of(name));
    data.orders.push_back(tasks);
  }
  if (data.orders.empty()) {
    std::vector<std::size_t> listed(data.names.size());
    for (std::size_t k = 0; k < listed.size(); ++k) listed[k] = k;
    data.orders.push_back(listed);
  }
  data.task_inputs = config.life.task_input == "one_hot" ? data.names.size() : 0;
  return data;
}

LifeData life_tasks(const Config& config) {
  LifeData data = life_layout(config);
  data.sites = life_sites(config);
  return data;
}

LifeData prepare_life(const Config& config) {
  LifeData data = life_tasks(config);
  // Each site's bound table over the water its forcing can bring (weather, storms: up to 4 K
  // below the coldest month, 3 K above the warmest) and the fouling of half a year untreated.
  for (const LifeSite& site : data.sites) {
    const SiteClimatology& c = site.climatology;
    const auto [warm_min, warm_max] = std::minmax_element(c.warm.begin(), c.warm.end());
    const auto [cold_min, cold_max] = std::minmax_element(c.cold.begin(), c.cold.end());
    const FoulingConfig& f = site.life.fouling;
    data.optimum.push_back(std::make_shared<const OptimalNetTable>(site.env.closed_cycle, *warm_min - 4.0,
                                                                   *warm_max + 3.0, *cold_min - 0.2, *cold_max + 0.2,
                                                                   f.cleaned_resistance + 182.0 * f.rate));
  }
  return data;
}

std::string life_label(const RunSpec& spec) {
  if (find_life_controller(spec.method) != nullptr || spec.method == kHindsight)
    return spec.method + " seed " + std::to_string(spec.seed);
  return spec.label();
}

std::vector<std::size_t> life_order(const Config& config, const LifeData& data, int order) {
  const std::vector<std::size_t>& pass = data.orders.at(static_cast<std::size_t>(order));
  std::vector<std::size_t> tasks;
  for (int c = 0; c < config.life.cycles; ++c) tasks.insert(tasks.end(), pass.begin(), pass.end());
  return tasks;
}

std::size_t task_at(const Config& config, long hour) {
  const int month = month_of_day(static_cast<double>(hour % kHoursPerYear) / 24.0);
  for (std::size_t k = 0; k < config.life.tasks.size(); ++k) {
    const std::vector<int>& months = config.life.tasks[k].months;
    if (std::find(months.begin(), months.end(), month) != months.end()) return k;
  }
  return 0;
}

namespace {

// One hour of the env under a learner's policy or a controller, from the observation.
using LifePolicy = std::function<StepResult(LifeEnv&, const float*)>;

// `years` of the site's sea from stream `stream`, then the hours of `months` in them.
HourlySea season_sea(const LifeSite& site, const std::vector<int>& months, long hours, std::uint64_t seed,
                     std::uint64_t stream) {
  HourlySea sea;
  for (long year = 0; static_cast<long>(sea.hours()) < hours; ++year) {
    const HourlySea full = life_sea(site, year * kHoursPerYear, kHoursPerYear, seed, stream);
    append_sea(sea, season_of(full, months));
    if (site.life.input != "none" && sea.hours() == 0) {
      throw InputError(site.life.input + ": no hour in months of a task");
    }
    if (site.life.input != "none") break;  // a record is what it is: the env starts it over
  }
  return sea;
}

LifeScore sum_of(const std::vector<LifeScore>& scores) {
  LifeScore total;
  for (const LifeScore& s : scores) {
    total.hours += s.hours;
    total.net_mwh += s.net_mwh;
    total.gross_mwh += s.gross_mwh;
    total.down_hours += s.down_hours;
    total.trip_hours += s.trip_hours;
    total.cleanings += s.cleanings;
    total.reward += s.reward;
  }
  return total;
}

// The policy through `sea` from a freshly cleaned plant; with `fixed` one task's site and
// conditions, else (a life at one site) each hour's from the task whose months hold it.
LifeScore run_stretch(const HourlySea& sea, const Config& config, const LifeData& data, const std::size_t* fixed,
                      std::uint64_t sensor_seed, const LifePolicy& policy, std::vector<LifeTraceRow>* trace = nullptr) {
  const std::size_t first = fixed != nullptr ? *fixed : task_at(config, sea.hour.front());
  const LifeSite& site = data.site(first);
  LifeEnv env(sea, site.life, site.env, data.conditions[first], new_plant_state(site.life.fouling), sensor_seed,
              kLifeEvalSensor + site.stream, {first, data.task_inputs});
  const float* observation = env.reset();
  LifeScore score;
  for (std::size_t h = 0; h < sea.hours(); ++h) {
    if (fixed == nullptr) {
      const std::size_t task = task_at(config, sea.hour[h]);
      env.set_conditions(data.conditions[task]);
      if (data.task_inputs > 0) env.set_task(task);
    }
    const double reading = env.scada().warm;
    const StepResult result = policy(env, observation);
    const HourOutcome& o = env.last_hour().outcome;
    if (trace != nullptr) {
      const LifeHour& last = env.last_hour();
      trace->push_back({sea.hour[h], last.warm, reading, last.cold, o.fouling, reading - last.warm, o.mean, o.down,
                        o.began_cleaning, o.tripped, o.plant.gross_kw, o.plant.net_kw});
    }
    score.hours += 1.0;
    score.net_mwh += o.net_kwh / 1000.0;
    score.gross_mwh += o.gross_kwh / 1000.0;
    score.down_hours += o.down ? 1.0 : 0.0;
    score.trip_hours += o.tripped ? 1.0 : 0.0;
    score.cleanings += o.began_cleaning ? 1.0 : 0.0;
    score.reward += result.reward;
    observation = result.truncated ? env.reset() : result.observation;
  }
  if (!std::isfinite(score.reward)) throw NumericalError("non-finite reward in an evaluation");
  return score;
}

bool traced(const Config& config, const RunSpec& spec) {
  const std::vector<std::string>& methods = config.life.trace_methods;
  return !config.experiment.seeds.empty() && spec.seed == config.experiment.seeds.front() &&
         std::find(methods.begin(), methods.end(), spec.method) != methods.end();
}

// The evaluation seas of a seed: each site's year(s), and each task's season in its site's.
struct EvaluationSeas {
  std::vector<HourlySea> years;    // by site
  std::vector<HourlySea> seasons;  // by task index
};

EvaluationSeas evaluation_seas(const Config& config, const LifeData& data, std::uint64_t seed) {
  EvaluationSeas seas;
  for (const LifeSite& site : data.sites) {
    seas.years.push_back(
        life_sea(site, 0, static_cast<long>(config.life.eval_years) * kHoursPerYear, seed, kLifeEvalSea));
  }
  for (std::size_t k = 0; k < config.life.tasks.size(); ++k) {
    const LifeTaskConfig& t = config.life.tasks[k];
    seas.seasons.push_back(season_of(seas.years[data.site_of[k]], t.months));
    if (seas.seasons.back().hours() == 0) {
      throw InputError("life.tasks." + t.name + ": the evaluation sea has no hour in its months");
    }
  }
  return seas;
}

std::vector<LifeScore> evaluate_tasks(const Config& config, const LifeData& data, const EvaluationSeas& seas,
                                      std::uint64_t seed, const std::function<LifePolicy(std::size_t)>& policy_for) {
  std::vector<LifeScore> scores;
  for (std::size_t k = 0; k < seas.seasons.size(); ++k) {
    scores.push_back(run_stretch(seas.seasons[k], config, data, &k, seed, policy_for(k)));
  }
  return scores;
}

LifePolicy agent_policy(const Learner& agent, const Eigen::VectorXf* parameters) {
  return [&agent, parameters](LifeEnv& env, const float* observation) {
    const Eigen::Map<const Eigen::MatrixXf> o(observation, env.observation_size(), 1);
    const Eigen::MatrixXf a =
        parameters != nullptr ? agent.deterministic_actions(o, *parameters) : agent.deterministic_actions(o);
    return env.step(a.data());
  };
}

// The controller's runs: no training, the same evaluations as a learner's after its last task.
LifeRun run_controller(const Config& config, const LifeData& data, const RunSpec& spec,
                       const LifeControllerInfo& info) {
  LifeRun run;
  run.spec = spec;
  run.tasks = life_order(config, data, spec.order);
  const auto seed = static_cast<std::uint64_t>(spec.seed);
  const EvaluationSeas seas = evaluation_seas(config, data, seed);
  // Each task's controller is designed for its own site's plant and climatology.
  const auto policy = [&](std::unique_ptr<LifeController>& controller, std::size_t task) -> LifePolicy {
    const LifeSite& site = data.site(task);
    controller = info.make({site.env, site.life, config.controllers, site.climatology, seed});
    return [&controller](LifeEnv& env, const float*) { return step_controller(env, *controller); };
  };
  std::unique_ptr<LifeController> controller;
  const std::vector<LifeScore> scores =
      evaluate_tasks(config, data, seas, seed, [&](std::size_t k) { return policy(controller, k); });
  run.scores.assign(run.tasks.size(), scores);  // nothing learned: the same after every task
  if (data.per_site) {
    run.annual = sum_of(scores);
    return run;
  }
  std::unique_ptr<LifeController> annual;
  run.annual = run_stretch(seas.years.front(), config, data, nullptr, seed, policy(annual, 0),
                           traced(config, spec) ? &run.trace : nullptr);
  return run;
}

LifeScore hindsight_score(const HourlySea& sea, const std::vector<LifeConditions>& conditions, const LifeData& data,
                          std::size_t site) {
  const LifeConfig& life = data.sites[site].life;
  const HindsightResult bound =
      hindsight_bound(sea, conditions, life, *data.optimum[site], life.fouling.cleaned_resistance);
  LifeScore score;
  score.hours = bound.hours;
  score.net_mwh = bound.net_mwh;
  score.down_hours = bound.down_hours;
  score.cleanings = bound.cleanings;
  return score;
}

// Each task's environment of a training position: its season's sea, long enough for the
// rollouts it will serve (the env starts its sea over if a run asks for more).
struct TaskEnv {
  std::unique_ptr<HourlySea> sea;  // on the heap: the env refers to it, and a TaskEnv moves
  std::unique_ptr<LifeEnv> env;
};

TaskEnv task_env(const Config& config, const LifeData& data, std::size_t task, long hours, std::uint64_t seed,
                 std::size_t stream) {
  TaskEnv t;
  const LifeSite& site = data.site(task);
  t.sea = std::make_unique<HourlySea>(
      season_sea(site, config.life.tasks[task].months, hours, seed, kLifeTrainSea + stream));
  t.env =
      std::make_unique<LifeEnv>(*t.sea, site.life, site.env, data.conditions[task], new_plant_state(site.life.fouling),
                                seed, kLifeTrainSensor + stream + site.stream, TaskIdentity{task, data.task_inputs});
  return t;
}

}  // namespace

LifeRun run_hindsight(const Config& config, const LifeData& data, int seed) {
  LifeRun run;
  run.spec = {kHindsight, 0.0, seed};
  run.tasks = life_order(config, data);
  const EvaluationSeas seas = evaluation_seas(config, data, static_cast<std::uint64_t>(seed));
  std::vector<LifeScore> scores;
  for (std::size_t k = 0; k < seas.seasons.size(); ++k) {
    scores.push_back(hindsight_score(seas.seasons[k],
                                     std::vector<LifeConditions>(seas.seasons[k].hours(), data.conditions[k]), data,
                                     data.site_of[k]));
  }
  run.scores.assign(run.tasks.size(), scores);
  if (data.per_site) {
    run.annual = sum_of(scores);
    return run;
  }
  std::vector<LifeConditions> hourly;
  for (long hour : seas.years.front().hour) hourly.push_back(conditions_at(config, data, hour));
  run.annual = hindsight_score(seas.years.front(), hourly, data, 0);
  return run;
}

std::vector<LifeTaskRow> life_task_table(const Config& config, const LifeData& data) {
  std::vector<LifeTaskRow> rows;
  const std::vector<std::size_t> first_order = life_order(config, data);
  for (int seed : config.experiment.seeds) {
    const auto s = static_cast<std::uint64_t>(seed);
    const EvaluationSeas seas = evaluation_seas(config, data, s);
    for (std::size_t k = 0; k < data.names.size(); ++k) {
      const auto position =
          static_cast<std::size_t>(std::find(first_order.begin(), first_order.end(), k) - first_order.begin());
      const HourlySea& eval = seas.seasons[k];
      const HourlySea train = season_sea(data.site(k), config.life.tasks[k].months, static_cast<long>(eval.hours()), s,
                                         kLifeTrainSea + position);
      for (const auto& [split, sea] : {std::pair<const char*, const HourlySea*>{"train", &train}, {"eval", &eval}}) {
        LifeTaskRow row{k, seed, split, static_cast<double>(sea->hours())};
        for (std::size_t h = 0; h < sea->hours(); ++h) {
          row.warm += sea->warm[h] / row.hours;
          row.cold += sea->cold[h] / row.hours;
        }
        row.bound_net_mwh =
            hindsight_score(*sea, std::vector<LifeConditions>(sea->hours(), data.conditions[k]), data, data.site_of[k])
                .net_mwh;
        rows.push_back(row);
      }
    }
  }
  return rows;
}

namespace {

// A learner's or reference's run through the life: one agent (single_task: one per position),
// the method's hooks and its consolidation schedule, the evaluations after each position.
class LearnerRun {
 public:
  LearnerRun(const Config& config, const LifeData& data, const RunSpec& spec, MethodHooks* hooks,
             const LifeObserver& observer)
      : config_(config),
        data_(data),
        hooks_(hooks),
        observer_(observer),
        seed_(static_cast<std::uint64_t>(spec.seed)),
        seas_(evaluation_seas(config, data, seed_)),
        n_steps_(config.ppo.n_steps),
        rollouts_((config.experiment.timesteps_per_task + n_steps_ - 1) / n_steps_),
        learner_(method_info(spec.method).learner),
        multitask_(has_role(spec.method, MethodRole::joint_reference)),
        single_task_(has_role(spec.method, MethodRole::per_task_reference)),
        curve_interval_(std::max<long>(config.experiment.eval_interval, 10 * n_steps_)) {
    run_.spec = spec;
    run_.tasks = life_order(config, data, spec.order);
    agent_ = fresh_agent();
    if (multitask_) {
      // One environment per task for the whole run, visited in turn.
      const std::size_t count = config.life.tasks.size();
      const long visits = static_cast<long>(run_.tasks.size()) * rollouts_ / static_cast<long>(count) + 1;
      for (std::size_t k = 0; k < count; ++k) {
        all_tasks_.push_back(task_env(config, data, k, visits * n_steps_, seed_, k));
        cursors_.push_back({all_tasks_.back().env->reset(), true});
      }
    }
    if (hooks != nullptr) schedule_.emplace(config.cl, spec.lambda, std::vector<double>{});
  }

  LifeRun run() {
    try {
      for (; j_ < run_.tasks.size(); ++j_) train_position();
      run_.annual = data_.per_site ? sum_of(run_.scores.back())
                                   : run_stretch(seas_.years.front(), config_, data_, nullptr, seed_,
                                                 agent_policy(*agent_, nullptr),
                                                 traced(config_, run_.spec) ? &run_.trace : nullptr);
    } catch (const NumericalError& e) {
      run_.status = RunStatus::failed;
      run_.error = life_label(run_.spec) + ": task " + data_.names[run_.tasks[std::min(j_, run_.tasks.size() - 1)]] +
                   " (" + std::to_string(j_ + 1) + " of " + std::to_string(run_.tasks.size()) + "): " + e.what();
    } catch (const RunInterrupted&) {
      run_.status = RunStatus::interrupted;
    }
    return run_;
  }

 private:
  std::unique_ptr<Learner> fresh_agent() const {
    return make_learner(learner_, life_observation_size(config_.life, data_.task_inputs), kLifeActionSize, config_,
                        static_cast<int>(seed_));
  }
  bool stop_requested() const { return observer_.stop != nullptr && observer_.stop->load(); }

  void train_position() {
    if (stop_requested()) throw RunInterrupted();
    const std::size_t task = run_.tasks[j_];
    if (single_task_ && j_ > 0) agent_ = fresh_agent();
    task_steps_ = 0;
    if (hooks_ != nullptr && (config_.cl.at_boundaries() || j_ == 0)) {
      hooks_->start_task(
          {agent_->policy_view(), agent_->parameters(), j_, run_.tasks.size(), agent_->transition_loss()});
    }
    const auto after = [this, task](long done) { after_rollout(task, done); };
    if (multitask_) {
      const auto count = static_cast<long>(all_tasks_.size());
      for (long r = 0; r < rollouts_; ++r) {
        const auto k = static_cast<std::size_t>((static_cast<long>(j_) * rollouts_ + r) % count);
        agent_->set_cursor(cursors_[k]);
        agent_->train_task(*all_tasks_[k].env, n_steps_, hooks_, nullptr, false);  // one rollout and update
        cursors_[k] = agent_->cursor();
        after((r + 1) * n_steps_);
      }
    } else {
      const TaskEnv own = task_env(config_, data_, task, rollouts_ * n_steps_, seed_, j_);
      agent_->train_task(*own.env, config_.experiment.timesteps_per_task, hooks_, after);
    }
    if (schedule_ && config_.cl.at_boundaries()) consolidate();
    std::vector<Eigen::VectorXf> keep(config_.life.tasks.size());
    run_.scores.push_back(evaluate_tasks(
        config_, data_, seas_, seed_, [&](std::size_t k) { return agent_policy(*agent_, parameters_for(k, keep)); }));
    if (observer_.task_done) observer_.task_done(run_);
  }

  void after_rollout(std::size_t task, long done) {
    const long before = run_.run_steps, task_steps_before = task_steps_;
    run_.run_steps += done - task_steps_;
    task_steps_ = done;
    if (schedule_) {
      // The detector watches the measured warm and deep water of every step served.
      const Eigen::Ref<const Eigen::MatrixXf> o = agent_->last_observations();
      for (Eigen::Index c = 0; c < o.cols(); ++c) {
        const float* column = o.col(c).data();
        const double warm = observed_warm(column), cold = observed_cold(column);
        schedule_->observe(before + c + 1, warm, (warm - cold) / config_.pipeline.features.delta_t_scale);
      }
    }
    if (hooks_ != nullptr) {
      hooks_->after_update({done - task_steps_before, agent_->last_rollout()});
      hooks_->constrain(agent_->parameters());
    }
    const long within = config_.life.curve_interval;
    const bool curve_due = within > 0 ? done / within > (done - agent_->update_steps()) / within
                                      : run_.run_steps - last_curve_ >= curve_interval_;
    if (curve_due) {
      const LifeScore now =
          run_stretch(seas_.seasons[task], config_, data_, &task, seed_, agent_policy(*agent_, nullptr));
      run_.curve.push_back({j_, run_.run_steps, now.net_mwh});
      last_curve_ = run_.run_steps;
    }
    if (schedule_ && hooks_ != nullptr && !config_.cl.at_boundaries() && schedule_->due(run_.run_steps)) {
      consolidate();
      hooks_->start_task(
          {agent_->policy_view(), agent_->parameters(), j_, run_.tasks.size(), agent_->transition_loss()});
    }
    if (stop_requested()) throw RunInterrupted();
  }

  void consolidate() {
    if (hooks_ == nullptr || !schedule_) return;  // the schedule exists only beside method hooks
    static const Eigen::MatrixXf kNoStates;       // a learner without rollouts (SAC)
    const RolloutBuffer* rollout = agent_->last_rollout();
    hooks_->constrain(agent_->parameters());
    hooks_->end_task({agent_->policy_view(), agent_->parameters(),
                      rollout != nullptr ? rollout->observations : kNoStates, agent_->method_rng(), rollout,
                      agent_->replay_buffer()});
    hooks_->set_strength(schedule_->consolidate(run_.run_steps, j_));
    run_.consolidations.push_back(schedule_->events().back());
  }

  // Which parameters evaluate task k after the current position: a task-aware method's own for
  // the last earlier position that trained it.
  const Eigen::VectorXf* parameters_for(std::size_t k, std::vector<Eigen::VectorXf>& keep) const {
    if (hooks_ == nullptr || !hooks_->task_aware()) return nullptr;
    for (std::size_t p = j_ + 1; p-- > 0;) {
      if (run_.tasks[p] != k) continue;
      if (p == j_) return nullptr;
      keep[k] = hooks_->task_parameters(p, agent_->parameters());
      return &keep[k];
    }
    return nullptr;
  }

  const Config& config_;
  const LifeData& data_;
  MethodHooks* hooks_;
  const LifeObserver& observer_;
  std::uint64_t seed_;
  EvaluationSeas seas_;
  long n_steps_, rollouts_;
  LearnerKind learner_;
  bool multitask_, single_task_;
  long curve_interval_;
  LifeRun run_;
  std::unique_ptr<Learner> agent_;
  std::vector<TaskEnv> all_tasks_;
  std::vector<EnvCursor> cursors_;
  std::optional<ConsolidationSchedule> schedule_;
  std::size_t j_ = 0;
  long task_steps_ = 0, last_curve_ = 0;
};

}  // namespace

LifeRun run_life(const Config& config, const LifeData& data, const RunSpec& spec, MethodHooks* hooks,
                 const LifeObserver& observer) {
  if (const LifeControllerInfo* controller = find_life_controller(spec.method)) {
    return run_controller(config, data, spec, *controller);
  }
  if (method_info(spec.method).kind == MethodKind::controller) {
    throw InputError("experiment.methods: " + spec.method +
                     " is a controller of the static plant; the plant's life runs its own controllers");
  }
  return LearnerRun(config, data, spec, hooks, observer).run();
}

}  // namespace otec
