#pragma once
// What a trained policy tells a plant's operator (`otec-crl control`): from a time series of
// measured water temperatures, the observation built as in training (the window's features,
// standardized by the checkpoint's regime statistics), the deterministic action, and the
// plant model's setpoints and predicted output for each row.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/env/otec_env.hpp"
#include "core/experiment/checkpoint.hpp"
#include "core/experiment/config.hpp"

namespace otec {

// One row of measurements: the window's SST features (°C) and the deep water under it.
struct Measurement {
  Features sst{};  // mean, std, min, max over the window's cells
  double cold = 0.0;
  // The water at the plant's warm intake, °C; NaN: the window's μSST (sst[0]). A plant whose
  // intake is below the surface (plant.warm_intake_depth) takes cooler water than the SST.
  double warm = std::numeric_limits<double>::quiet_NaN();
};

// Windows over a single measured warm-water series: row t's features are over rows
// t − time_steps + 1 … t (one spatial cell, so the spread is the series' own); the first
// time_steps − 1 rows complete no window and give none. `cold` is each row's own T_c.
std::vector<Measurement> point_windows(const std::vector<double>& warm, const std::vector<double>& cold,
                                       int time_steps);

struct Setpoint {
  ControlVector controls{};  // the plant's controls in [0, 1], named by its actions
  PlantValues plant{};       // the plant model's quantities, named by its quantities
  double reward = 0.0;       // the regime's reward of this row, as training scored it
};

// The policy of a checkpoint, loaded once, on measurements standardized with the statistics of
// `regime` (one of the checkpoint's regimes; its reward penalties from the config). Each
// measurement's setpoint depends on it alone (every product is one chain per column), so a
// stream of single rows gets the floats of one batch.
class PolicySetpoints {
 public:
  PolicySetpoints(const Checkpoint& checkpoint, const Config& config, const std::string& regime);
  std::vector<Setpoint> operator()(const std::vector<Measurement>& rows) const;
  const PlantInfo& plant() const { return plant_; }
  const std::string& regime() const { return site_.config.name; }

 private:
  const Config& config_;
  const PlantInfo& plant_;
  Regime site_;  // the regime's name, reward and standardization; its samples are the rows
  bool cold_feature_ = false;
  PpoAgent agent_;
};

}  // namespace otec
