#pragma once
// The continual protocol over a plant's life (docs/plant_life.md): the tasks of `life.tasks`
// (seasons, with or without working chlorination, a sensor-fault epoch), trained in order
// `life.cycles` times, each for experiment.timesteps_per_task hourly steps of simulated plant
// under that task's conditions; after each task, every task's evaluation season is run by the
// deterministic policy from a freshly cleaned plant, and after the last the whole evaluation
// year. A classical controller runs the same evaluations without training. Every run draws its
// seas from its own seed: the same seed gives every method the same weather.
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/cl/consolidation_schedule.hpp"
#include "core/control/hindsight.hpp"
#include "core/experiment/config.hpp"
#include "core/experiment/life_setup.hpp"
#include "core/experiment/protocol.hpp"
#include "core/life/hourly_sea.hpp"
#include "core/life/plant_life.hpp"

namespace otec {

// Random streams of a run's seed for its seas and its warm sensor's walk, each its own (beside
// PpoAgent's, which are < 1000).
enum LifeStream : std::uint64_t {
  kLifeTrainSea = 5000,     // + the task's position in the training order
  kLifeTrainSensor = 6000,  // + the task's position in the training order
  kLifeEvalSea = 7000,
  kLifeEvalSensor = 8000,
};

// What a stretch of the life delivered under one controller.
struct LifeScore {
  double hours = 0.0, net_mwh = 0.0, gross_mwh = 0.0;
  double down_hours = 0.0;  // cleaning
  double trip_hours = 0.0;  // pumps on, cycle stalled
  double cleanings = 0.0;
  double reward = 0.0;  // Σ of the env's rewards
  // The share of hours the plant was available to make power: neither cleaned nor tripped.
  double availability() const { return hours > 0.0 ? (hours - down_hours - trip_hours) / hours : 0.0; }
};

// The evaluation of the task being trained, during its training.
struct LifeCurvePoint {
  std::size_t position = 0;  // in the training order
  long step = 0;             // env steps of the run
  double net_mwh = 0.0;      // on the task's evaluation season
};

// One hour of a traced evaluation year (life_trace.csv): what the sea, the plant and the
// controller did.
struct LifeTraceRow {
  long hour = 0;
  double warm = 0.0, measured_warm = 0.0, cold = 0.0;  // °C: true, as the controller read it, deep
  double fouling = 0.0, sensor_bias = 0.0;             // m² K/W, K
  ClosedCycleControls controls{};                      // the hour's mean setpoints
  bool down = false, began_cleaning = false, tripped = false;
  double gross_kw = 0.0, net_kw = 0.0;
};

struct LifeRun {
  RunSpec spec;                                // spec.order: the index in LifeData::order_names
  std::vector<std::size_t> tasks;              // task index of each training position
  std::vector<std::vector<LifeScore>> scores;  // after position j, on every task's evaluation season
  LifeScore annual;                            // the final controller over the evaluation year(s)
  std::vector<LifeTraceRow> trace;             // that year hour by hour, for life.trace_methods at the first seed
  std::vector<LifeCurvePoint> curve;
  std::vector<ConsolidationEvent> consolidations;
  long run_steps = 0;
  RunStatus status = RunStatus::complete;
  std::string error;
};

// What every run shares, read-only: the sites with their plants and climatologies, each task's
// site and conditions, the training orders, and each site's hindsight table of the model's
// optimal net.
struct LifeData {
  std::vector<LifeSite> sites;
  std::vector<std::size_t> site_of;        // by task index
  std::vector<LifeConditions> conditions;  // by task index
  std::vector<std::string> names;          // by task index
  // The training orders, as task indices of one pass (life.orders; one: the tasks as listed).
  std::vector<std::vector<std::size_t>> orders;
  std::vector<std::string> order_names;  // by order; empty without life.orders
  std::size_t task_inputs = 0;           // the one-hot's rows (life.task_input: one_hot), else 0
  // life.sites: tasks at several sites. There is no one evaluation year then; the "annual"
  // score is the sum of the final evaluations over the tasks' seasons.
  bool per_site = false;
  std::vector<std::shared_ptr<const OptimalNetTable>> optimum;  // by site
  const LifeSite& site(std::size_t task) const { return sites[site_of[task]]; }
};
// The tasks' names, sites, conditions and orders alone, from the config (what a report needs).
LifeData life_layout(const Config& config);
// The layout and the sites, without the bound's tables (an environment's needs).
LifeData life_tasks(const Config& config);
// life_tasks and the bound's tables.
LifeData prepare_life(const Config& config);

// "ppo_ewc λ=30 seed 42", "rls_model seed 42": RunSpec::label for a learner, the name for a controller.
std::string life_label(const RunSpec& spec);

// The training order `order` of data.orders, life.cycles times.
std::vector<std::size_t> life_order(const Config& config, const LifeData& data, int order = 0);

// The task of the life's hour `hour` in the evaluation year of a life at one site: the task
// whose months hold it (the first task for a month none holds).
std::size_t task_at(const Config& config, long hour);
inline const LifeConditions& conditions_at(const Config& config, const LifeData& data, long hour) {
  return data.conditions[task_at(config, hour)];
}

// The method name of the hindsight bound's rows.
inline constexpr const char* kHindsight = "hindsight";

// The hindsight bound (core/control/hindsight.hpp) on the evaluation seas of `seed`, as a run:
// the same scores after every position.
LifeRun run_hindsight(const Config& config, const LifeData& data, int seed);

// One task's season at one seed on one split (life_tasks.csv): its sea's mean water and the
// hindsight bound's net. The evaluation split is the seed's evaluation sea; the training split
// is the first year of the sea the task trains on in the first order (other years of the same
// weather process: the two share no hour).
struct LifeTaskRow {
  std::size_t task = 0;
  int seed = 0;
  std::string split;  // train | eval
  double hours = 0.0, warm = 0.0, cold = 0.0, bound_net_mwh = 0.0;
};
std::vector<LifeTaskRow> life_task_table(const Config& config, const LifeData& data);

// Progress and interruption: `task_done` after each training position (from the run's thread).
struct LifeObserver {
  std::function<void(const LifeRun&)> task_done;
  const std::atomic<bool>* stop = nullptr;
};

// A learner or reference (PPO with the method's hooks, nullptr for PPO alone) through the
// life, or a classical controller of core/control/life_controllers.hpp (no hooks).
LifeRun run_life(const Config& config, const LifeData& data, const RunSpec& spec, MethodHooks* hooks,
                 const LifeObserver& observer = {});

}  // namespace otec
