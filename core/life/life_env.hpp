#pragma once
// The plant's life as an environment (docs/plant_life.md), what an operator's SCADA shows: the
// observation is what was measured (the warm sensor's reading, not the true water), last hour's
// gross and net kW, flows and pressures, hours since cleaning and a short history; the action is
// the three setpoints and the cleaning decision; the reward is the hour's net energy, less a
// penalty for an hour the pumps ran while the cycle stalled. An episode is life.episode_hours;
// the plant does not start over at a new episode, its life goes on, and so does the sea.
#include <array>
#include <cstdint>
#include <vector>

#include "core/env/env_config.hpp"
#include "core/env/otec_env.hpp"
#include "core/life/cleaning_action.hpp"
#include "core/life/hourly_sea.hpp"
#include "core/life/plant_life.hpp"

namespace otec {

constexpr int kLifeActionSize = 4;  // warm flow, cold flow, evaporator pressure, clean
// Observation rows before the history: measured warm and cold, gross and net kW, three applied
// setpoints, evaporator and condenser pressures, hours since cleaning, cleaning under way, hours
// since recalibration, the clock (sin and cos of the hour of the day and of the day of the year).
constexpr int kLifeObservationBase = 16;
// `tasks`: the one-hot of the task's index that life.task_input = one_hot appends (0: none).
inline int life_observation_size(const LifeConfig& life, std::size_t tasks = 0) {
  return kLifeObservationBase + 2 * life.history_hours + static_cast<int>(tasks);
}

// The task a learner is told it is in (life.task_input: one_hot): index `index` of `count`
// rows at the observation's end; count 0 tells nothing.
struct TaskIdentity {
  std::size_t index = 0, count = 0;
};

// The observation's fixed scales (life_env.cpp): row 0 is (T_w − 26)/3, row 1 (T_c − 6)/2.
constexpr double kWarmCentre = 26.0, kWarmScale = 3.0;  // °C
constexpr double kColdCentre = 6.0, kColdScale = 2.0;   // °C
// The measured warm and deep water an observation shows, °C.
inline double observed_warm(const float* observation) { return kWarmScale * observation[0] + kWarmCentre; }
inline double observed_cold(const float* observation) { return kColdScale * observation[1] + kColdCentre; }

// What the operator's SCADA shows at the start of an hour, in physical units: what the
// observation encodes, and what the classical controllers read.
struct ScadaReading {
  long hour = 0;                                     // of the life (the next step's)
  int hour_of_day = 0;                               // on the life's clock
  int day_of_year = 0;                               // 0-364
  bool decision = false;                             // the cleaning decision is read this hour
  double warm = 0.0, cold = 0.0;                     // measured, °C (the warm reading carries the sensor's bias)
  double gross_kw = 0.0, net_kw = 0.0;               // the hour before
  double evaporator_kpa = 0.0, condenser_kpa = 0.0;  // the hour before (0 when the cycle did not run)
  bool tripped = false;                              // the hour before
  ClosedCycleControls applied{};                     // the setpoints in force
  long hours_since_cleaning = 0, cleaning_left = 0, hours_since_recalibration = 0;
};

// One hour as it happened, for the plant-life outputs.
struct LifeHour {
  long hour = 0;  // of the life
  double warm = 0.0, cold = 0.0, measured_warm = 0.0;
  HourOutcome outcome;
  bool asked_clean = false;
  double reward = 0.0;
};

class LifeEnv final : public Environment {
 public:
  // `sea` must outlive the env (the configs are copied). Stream `sensor_stream` of `sensor_seed`
  // draws the bias's walk. A life longer than the sea starts the sea over (give it the hours the
  // run will take).
  LifeEnv(const HourlySea& sea, const LifeConfig& life, const EnvConfig& env, const LifeConditions& conditions,
          const PlantLifeState& start, std::uint64_t sensor_seed, std::uint64_t sensor_stream, TaskIdentity task = {});

  // A new episode. The first starts the life at the sea's first hour; later ones go on from
  // where the plant and the sea stand.
  const float* reset() override;
  // The learner's action: the three setpoints and the cleaning decision as life.cleaning_action
  // reads it.
  StepResult step(const float* action) override;
  // The setpoints of `action` and an operator's own cleaning decision (the classical
  // controllers), taken at a decision hour only.
  StepResult step(const float* action, bool clean);

  int observation_size() const { return static_cast<int>(observation_.size()); }
  const PlantLifeState& state() const { return state_; }
  const LifeHour& last_hour() const { return last_; }
  const ScadaReading& scada() const { return scada_; }
  // What the operator does not choose, from the next step on (an evaluation year's seasons).
  void set_conditions(const LifeConditions& conditions) { conditions_ = conditions; }
  // The task the observation names from the next step on (its count fixed at construction).
  void set_task(std::size_t index);
  long hours() const { return hours_; }  // steps since construction

 private:
  void observe(double measured_warm, double measured_cold);

  const HourlySea& sea_;
  const CleaningAction& cleaning_;
  LifeConfig life_;
  EnvConfig env_;
  LifeConditions conditions_;
  TaskIdentity task_;
  ActionMap map_;
  PlantLifeState state_;
  Rng sensor_;
  std::size_t position_ = 0;  // the sea's hour the next step runs in (wraps at its end)
  long hours_ = 0;
  int episode_step_ = 0;
  bool started_ = false;
  std::vector<double> warm_history_, net_history_;  // of the hours before it, newest first
  LifeHour last_;
  ScadaReading scada_;
  std::vector<float> observation_;
  struct Clock {
    double sin = 0.0, cos = 1.0;
  };
  std::array<Clock, 24> day_clock_{};    // by hour of the day
  std::array<Clock, 365> year_clock_{};  // by day of the year
};

}  // namespace otec
