#pragma once
#include <string>

#include "core/common/config_schema.hpp"

namespace otec {

// `data.sst`: where the sea-surface-temperature fields come from.
struct SstSourceConfig {
  std::string files;     // a path, a glob, or a directory of *.nc / *.cdf files
  std::string variable;  // empty: auto-detect by standard_name, then analysed_sst / sst / SST
};

// `data`: the SST source and the cold-water reservoir of the OTEC plant.
struct DataConfig {
  SstSourceConfig sst;
  double cold_water_temperature = 4.5;  // °C of the deep (≈1000 m) intake water
};

inline void describe(ConfigVisitor& v, SstSourceConfig& c) {
  v.field({"files", &c.files, "NetCDF SST file, glob or directory (files ordered by time)", true});
  v.field({"variable", &c.variable, "SST variable name; empty = auto-detect (standard_name, analysed_sst, sst, SST)"});
}

inline void describe(ConfigVisitor& v, DataConfig& c) {
  v.section("sst", "SST source", [&c](ConfigVisitor& s) { describe(s, c.sst); });
  v.field({"cold_water_temperature", &c.cold_water_temperature, "deep cold-water temperature T_cold, °C"});
}

}  // namespace otec
