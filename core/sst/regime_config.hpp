#pragma once
// The config of the data pipeline after ingestion: how windows become features, how samples
// split, and the regimes (region × time selection × reward).
#include <string>
#include <vector>

#include "core/common/config_schema.hpp"

namespace otec {

struct WindowConfig {
  int lat_cells = 3;    // window height in grid cells
  int lon_cells = 3;    // window width in grid cells
  int time_steps = 1;   // window length in selected time steps
  int lat_stride = 1;   // cells between window starts, north-south
  int lon_stride = 1;   // cells between window starts, east-west
  int time_stride = 1;  // time steps between window starts
};

struct FeatureConfig {
  WindowConfig window;
  double min_valid_fraction = 0.5;         // drop windows with fewer valid (ocean) cells than this
  std::string standardize = "per_regime";  // per_regime | global | none (paper §3.3: per_regime)
  double delta_t_scale = 40.0;             // ΔT̂ = (μSST − T_cold) / delta_t_scale
  bool cold_water = false;                 // observe the window's T_c as a fifth standardized feature
};

struct SplitConfig {
  double train_fraction = 0.8;  // first fraction of each regime's samples trains; 1 = evaluate on train too
};

struct RegionConfig {
  std::vector<double> lat;  // [south, north], degrees, inclusive of cell centres
  std::vector<double> lon;  // [west, east], degrees east; -180..180 or 0..360; [160, 200] crosses the dateline
};

// Per-regime reward weights of Eq. 5/6: r = P − α·f − β·p.
struct RewardConfig {
  double flow_penalty = 0.0;      // α
  double pressure_penalty = 0.0;  // β
};

struct RegimeConfig {
  std::string name;
  std::string description;
  RegionConfig region;
  std::vector<int> months = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  std::vector<std::string> time_range;  // optional ["YYYY-MM-DD", "YYYY-MM-DD"], inclusive
  RewardConfig reward;
};

// The four COADS regimes of configs/paper.yaml (the defaults of `regimes:`).
std::vector<RegimeConfig> default_regimes();

void describe(ConfigVisitor& v, WindowConfig& c);
void describe(ConfigVisitor& v, FeatureConfig& c);
void describe(ConfigVisitor& v, SplitConfig& c);
void describe(ConfigVisitor& v, RegimeConfig& c);

}  // namespace otec
