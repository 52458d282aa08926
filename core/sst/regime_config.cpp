#include "core/sst/regime_config.hpp"

namespace otec {

std::vector<RegimeConfig> default_regimes() {
  const std::vector<int> all = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  return {
      {"T1", "High-temperature stable (dry-season peak)", {{-10, 10}, {90, 150}}, all, {}, {0.0, 0.0}},
      {"T2", "Moderate, transitional (Hawaii, an OTEC site)", {{5, 25}, {-165, -145}}, all, {}, {0.5, 0.0}},
      {"T3", "Low-temperature variable (upwelling)", {{-5, 5}, {-110, -80}}, {8, 9, 10}, {}, {0.0, 0.5}},
      {"T4", "Mixed / inter-annual shift", {{-5, 5}, {-110, -80}}, all, {}, {0.7, 0.7}},
  };
}

void describe(ConfigVisitor& v, WindowConfig& c) {
  v.field({"lat_cells", &c.lat_cells, "window height in grid cells"});
  v.field({"lon_cells", &c.lon_cells, "window width in grid cells"});
  v.field({"time_steps", &c.time_steps, "window length in selected time steps"});
  v.field({"lat_stride", &c.lat_stride, "cells between window starts, north-south"});
  v.field({"lon_stride", &c.lon_stride, "cells between window starts, east-west"});
  v.field({"time_stride", &c.time_stride, "time steps between window starts"});
}

void describe(ConfigVisitor& v, FeatureConfig& c) {
  v.section("window", "sliding window", [&c](ConfigVisitor& s) { describe(s, c.window); });
  v.field({"min_valid_fraction", &c.min_valid_fraction, "drop windows with a smaller fraction of valid cells"});
  v.field({"standardize",
           &c.standardize,
           "z-score fitted on: per_regime (each train split), global (first regime's) or none",
           false,
           {"per_regime", "global", "none"}});
  v.field({"delta_t_scale", &c.delta_t_scale, "°C; ΔT̂ = (μSST − T_cold) / delta_t_scale"});
  v.field({"cold_water", &c.cold_water,
           "observe the window's deep-water T_c (data.cold_water) as a fifth standardized feature"});
}

void describe(ConfigVisitor& v, SplitConfig& c) {
  v.field(
      {"train_fraction", &c.train_fraction, "first fraction of each regime's samples that trains; 1 = eval on train"});
}

void describe(ConfigVisitor& v, RegimeConfig& c) {
  v.field({"name", &c.name, "regime name (unique)", true});
  v.field({"description", &c.description, "one line shown in tables"});
  v.section("region", "box of cell centres", [&c](ConfigVisitor& s) {
    s.field({"lat", &c.region.lat, "[south, north] degrees north", true});
    s.field({"lon", &c.region.lon, "[west, east] degrees east (-180..180 or 0..360)", true});
  });
  v.field({"months", &c.months, "months (1-12) selected"});
  v.field({"time_range", &c.time_range, "optional [first, last] dates YYYY-MM-DD, inclusive"});
  v.section("reward", "Eq. 5/6 penalties", [&c](ConfigVisitor& s) {
    s.field({"flow_penalty", &c.reward.flow_penalty, "α: reward −= α·f"});
    s.field({"pressure_penalty", &c.reward.pressure_penalty, "β: reward −= β·p"});
  });
}

}  // namespace otec
