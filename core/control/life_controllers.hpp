#pragma once
// The classical controllers an operator would run on the plant's life (docs/plant_life.md), one
// table entry each. Each reads the SCADA (the measured water, last hour's kW and pressures, the
// setpoints in force, hours since cleaning) and gives the hour's action as a policy would: the
// three setpoints through the env's action map and the cleaning decision.
//   design_schedule  the setpoints optimal at the site's annual-mean water and the design
//                    fouling, held; cleaning on a fixed schedule (industry practice);
//   esc_schedule     PI regulation at the turbine's rating and extremum seeking on the net kW,
//                    one setpoint stepped every hour; the fixed schedule;
//   gain_scheduled   a table of the model's optimal setpoints over the measured warm and deep
//                    water at the design fouling; the fixed schedule;
//   rls_model        the model's optimum at the fouling estimated online by recursive least
//                    squares from the measured gross; it cleans when the energy the fouling has
//                    cost since the last cleaning reaches what a cleaning's downtime costs.
// The schedule's interval is the economic one at design conditions, T* = √(2 D P / k): D the
// cleaning's days, P the clean plant's optimal net, k the rate fouling takes it down untreated.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/control/controller_config.hpp"
#include "core/env/env_config.hpp"
#include "core/life/hourly_sea.hpp"
#include "core/life/life_env.hpp"

namespace otec {

class LifeController {
 public:
  virtual ~LifeController() = default;
  // The hour's action: kLifeActionSize floats in the policy's space ([−1, 1]), the last one
  // the controller's own cleaning decision, > 0 for "clean now" (whatever life.cleaning_action
  // makes of a learner's).
  virtual void act(const ScadaReading& reading, float* action) = 0;
};

// One hour of `env` under `controller`.
StepResult step_controller(LifeEnv& env, LifeController& controller);

// What every controller is designed from: the plant as built, the site's climatology, the life's
// constants, the seed (the model's error signs).
struct LifeDesign {
  const EnvConfig& env;
  const LifeConfig& life;
  const ControllerConfig& controllers;
  const SiteClimatology& site;
  std::uint64_t seed = 0;
};

struct LifeControllerInfo {
  std::string name;     // in experiment.methods and the CSVs
  std::string display;  // in tables
  std::string meaning;  // one line
  std::unique_ptr<LifeController> (*make)(const LifeDesign&) = nullptr;
};

const std::vector<LifeControllerInfo>& life_controllers();
// nullptr when `name` is not a life controller.
const LifeControllerInfo* find_life_controller(const std::string& name);

// The model's best setpoints for water `warm`, `cold` (°C) and warm-side fouling (m² K/W): a
// pattern search from `start` along the 26 directions of {−1, 0, 1}³, the step halved from
// `first` while it is at least `last`. `net_kw` is the model's net there.
struct SetpointOptimum {
  ClosedCycleControls controls{};
  double net_kw = 0.0;
};
struct SearchSteps {
  double first = 0.05, last = 1e-3;
};
SetpointOptimum best_setpoints(const ClosedCycleConfig& plant, double warm, double cold, double fouling,
                               const ClosedCycleControls& start, const SearchSteps& steps = {});
// The same from the best point of an 11³ grid (no start needed; ≈ 1 ms).
SetpointOptimum best_setpoints(const ClosedCycleConfig& plant, double warm, double cold, double fouling);

// The fixed schedule's interval, days (life.schedule_days, or the economic one when that is 0).
double schedule_days(const LifeDesign& design);

}  // namespace otec
