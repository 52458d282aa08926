#pragma once
// The sequential protocol (paper §3.6, Eq. 8, Algorithm 1): one agent trained on tasks
// T1 → … → Tn with parameters and Adam moments carried over, evaluated deterministically
// on every regime's eval split after each task. Every run of every command goes through
// run_protocol.
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/cl/consolidation_schedule.hpp"
#include "core/env/otec_env.hpp"
#include "core/experiment/config.hpp"
#include "core/rl/learner.hpp"
#include "core/rl/method_hooks.hpp"
#include "core/rl/ppo_agent.hpp"

namespace otec {

// The regimes as the agent sees them, built once and shared read-only by all runs.
struct ExperimentData {
  std::vector<Regime> regimes;
  std::vector<RegimeSplit> train;
  std::vector<RegimeSplit> eval;
  std::vector<double> oracle_train, oracle_eval, random_eval;  // per regime, mean per step
  std::vector<double> oracle_net_kw;  // per regime, a physical plant's oracle mean net power (empty: Eq. 4)
  // Per regime and train sample, the oracle's and random controls' reward: the online
  // regret's references (only for Config::nonstationary(); else empty).
  std::vector<std::vector<double>> sample_oracle, sample_random;
  // What the outputs need of the protocol (docs/experiments.md).
  struct Protocol {
    bool nonstationary = false;        // Config::nonstationary(): the stream's CSVs are written too
    int passes = 1;                    // experiment.cycles under `cyclic`: the outputs carry a cycle column
    long steps_per_task = 0;           // env steps of a task (whole rollouts)
    long transition_steps = 0;         // gradual: the ramp before each boundary; 0 = abrupt
    bool detects = false;              // cl.consolidate: detected (detection.csv)
    bool train_stats = true;           // experiment.train_stats (train_stats.csv)
    const PlantInfo* plant = nullptr;  // env.plant's table entry: plant.csv's quantities
  } protocol;
  std::size_t index_of(const std::string& regime) const;  // throws InputError if unknown
};

// The data pipeline of env.plant: its regimes at the plant's intake depths, with deep water
// from data for a physical plant.
PipelineConfig plant_pipeline(const Config& config);
ExperimentData prepare_experiment(const Config& config);
ExperimentData::Protocol protocol_of(const Config& config);

struct RunSpec {
  std::string method = "ppo";
  double lambda = 0.0;
  int seed = 42;
  int order = 0;              // the task order's index (the plant's life: life.orders)
  std::string label() const;  // "ppo seed 42", "ppo_ewc λ=5000 seed 42", "ppo seed 42 order 2"
};

// One learning-curve evaluation (Fig. 6): during training of `task`, after `step` env steps
// of the whole run, the mean reward on every regime's eval split.
struct CurvePoint {
  std::size_t task;
  long step;
  std::vector<double> rewards;
};

// One update's diagnostics (train_stats.csv): during training of `task`, after `step` env steps
// of the run, the learner's quantities (update_quantity_names(learner, actions)), the method's
// penalty among them.
struct UpdateRecord {
  std::size_t task;
  long step;
  std::vector<double> values;
};

// The online reward over the whole training stream (docs/experiments.md): sums over every env step
// served, beside the oracle's and random controls' rewards on the same samples.
struct StreamTotals {
  long steps = 0;
  double reward = 0.0, oracle = 0.0, random = 0.0;
  double mean_reward() const { return steps > 0 ? reward / static_cast<double>(steps) : 0.0; }
  // 1 − normalized regret = (Σr − Σr_random)/(Σr_oracle − Σr_random).
  double normalized() const { return oracle != random ? (reward - random) / (oracle - random) : 0.0; }
};

enum class RunStatus { complete, failed, interrupted };
const char* run_status_name(RunStatus status);

struct RunResult {
  RunSpec spec;
  std::vector<std::size_t> tasks;              // regime index of each task, in training order
  std::vector<std::vector<double>> rewards;    // R[j][k]: after task j, on regime k (Eq. 15)
  std::vector<std::vector<PlantMeans>> plant;  // a physical plant's output, like rewards (empty for Eq. 4)
  std::vector<CurvePoint> curve;
  std::vector<UpdateRecord> updates;               // every update of the learner (experiment.train_stats)
  std::vector<ConsolidationEvent> consolidations;  // every consolidation of the method
  StreamTotals online;
  long run_steps = 0;  // env steps trained so far
  long last_eval = 0;  // run step of the last learning-curve evaluation
  RunStatus status = RunStatus::complete;
  std::string error;  // why it failed: run, task, step and what was not finite
  bool complete() const { return status == RunStatus::complete; }
};

// What an observer sees when a run finishes a task (progress, checkpoints).
struct TaskSnapshot {
  const RunSpec& spec;
  std::size_t task;                    // index in training order
  std::string regime;                  // the regime just trained
  long steps;                          // env steps of this task
  const std::vector<double>& rewards;  // R[task][k] for every regime k
  const Learner& agent;
  const MethodHooks* hooks;
  const RunResult& history;    // everything up to and including this task
  std::string protocol_state;  // the stream's and the consolidation schedule's state, for --resume
  bool within_task = false;    // a checkpoint within the task (experiment.checkpoint_every): `steps` of it
                               // trained, `rewards` those of the task before (empty for the first)
};

struct RunObserver {
  std::function<void(const TaskSnapshot&)> task_done;  // may be called from several threads
  // Within a task, every experiment.checkpoint_every env steps (TaskSnapshot::within_task).
  std::function<void(const TaskSnapshot&)> task_progress;
  const std::atomic<bool>* stop = nullptr;  // set: stop at the next step boundary
  bool stop_requested() const { return stop != nullptr && stop->load(std::memory_order_relaxed); }
};

// Where a resumed run picks up: the results of its completed tasks and how to put the agent
// and the hooks back in the state they had after the last of them.
struct ResumePoint {
  RunResult history;
  std::function<void(Learner&, MethodHooks*)> restore;
  std::string protocol_state;  // TaskSnapshot::protocol_state of that task end
  long task_steps = 0;         // > 0: env steps of the next task already trained (a checkpoint within it)
};

// The task order a run trains: `tasks` once, or `experiment.cycles` times under `cyclic`.
std::vector<std::size_t> training_order(const Config& config, const std::vector<std::size_t>& tasks);
// W1 between the train ΔT̂ of tasks j and j + 1 of `tasks`, for the shift schedule at known
// boundaries (empty for any other cl setting).
std::vector<double> boundary_distances(const Config& config, const ExperimentData& data,
                                       const std::vector<std::size_t>& tasks);
// The 1-based cycle of task position j when `tasks` of a run holds `passes` cycles.
inline std::size_t cycle_of(std::size_t j, std::size_t task_count, int passes) {
  return j / (task_count / static_cast<std::size_t>(passes)) + 1;
}

// Which parameters each regime is evaluated with: the agent's own, or, for a task-aware method
// (PackNet), the method's for the last position ≤ `current` of `tasks` that trained the regime
// (the agent's own for the current position and for regimes not trained yet).
struct TaskMasks {
  const MethodHooks* method = nullptr;
  const std::vector<std::size_t>* tasks = nullptr;
  std::size_t current = 0;
};

// Mean per-step reward of the deterministic policy on each regime's eval split.
std::vector<double> evaluate_all(const Learner& agent, const ExperimentData& data, const EnvConfig& env,
                                 const TaskMasks& masks = {});
// A physical plant's mean output under the deterministic policy on each regime's eval split.
std::vector<PlantMeans> evaluate_plant_all(const Learner& agent, const ExperimentData& data, const EnvConfig& env,
                                           const TaskMasks& masks = {});

// (R − R_random) / (R_oracle − R_random): 0 for random controls, 1 for the oracle.
double normalized_score(double reward, double oracle, double random);

// A fresh learner of `kind` for the config's networks and hyperparameters, from `seed`.
std::unique_ptr<Learner> make_learner(LearnerKind kind, int observation_size, int action_size, const Config& config,
                                      int seed);

// Trains one run through `tasks` (from `resume` if given). A run whose numbers stop being
// finite comes back `failed` with the reason; one stopped by observer.stop, `interrupted`.
RunResult run_protocol(const Config& config, const ExperimentData& data, const RunSpec& spec,
                       const std::vector<std::size_t>& tasks, MethodHooks* hooks, const RunObserver& observer,
                       const ResumePoint* resume = nullptr);

}  // namespace otec
