#pragma once
// A thermal regime ready for the environment: its samples (window features, °C) split into
// train and eval, the standardization fitted on train, and the Table III statistics.
#include <array>
#include <vector>

#include "core/sst/box_field.hpp"
#include "core/sst/regime_config.hpp"
#include "core/sst/sst_config.hpp"

namespace otec {

constexpr std::size_t kFeatureCount = 4;  // [mean, std, min, max] — paper Eq. 2
using Features = std::array<double, kFeatureCount>;

struct Sample {
  CalendarDate time;  // first time step of the window
  double lat = 0.0;   // window centre
  double lon = 0.0;
  Features raw{};       // °C
  double dt_hat = 0.0;  // (mean − T_cold) / delta_t_scale
};

// z = (x − mean) / std per feature.
struct Standardization {
  Features mean{0.0, 0.0, 0.0, 0.0};
  Features std{1.0, 1.0, 1.0, 1.0};
  Features apply(const Features& x) const;
};

struct RegimeStats {
  std::size_t valid_cells = 0;                                         // over the box and the selected times
  double mu_sst = 0.0, sigma_sst = 0.0, min_sst = 0.0, max_sst = 0.0;  // over those cells, population σ
  double dt_hat_mean = 0.0;                                            // over all samples
  std::size_t windows = 0;                                             // windows considered
  std::size_t windows_dropped = 0;                                     // below min_valid_fraction
};

struct Regime {
  RegimeConfig config;
  std::vector<Sample> train;
  std::vector<Sample> eval;  // the same samples as train when train_fraction is 1
  Standardization standardization;
  RegimeStats stats;
};

struct PipelineConfig {
  DataConfig data;
  FeatureConfig features;
  SplitConfig split;
  std::vector<RegimeConfig> regimes;
};

// Samples of one box, time-major, then latitude ascending, then eastward.
std::vector<Sample> window_samples(const BoxField& box, const FeatureConfig& features, double cold_water_temperature,
                                   RegimeStats& stats);

// Fits mean and population std per feature; a constant feature keeps std 1.
Standardization fit_standardization(const std::vector<Sample>& samples);

// The whole pipeline: catalog → boxes → windows → split → standardization. Throws InputError
// naming the regime when it selects nothing or leaves fewer than 2 samples in a split.
std::vector<Regime> build_regimes(const PipelineConfig& config);

}  // namespace otec
