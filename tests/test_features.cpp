// Windows → features, the split, standardization, and the COADS regimes of configs/paper.yaml.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "core/common/errors.hpp"
#include "core/experiment/config.hpp"
#include "core/sst/regime.hpp"
#include "tests/synthetic_netcdf.hpp"

using namespace otec;
using otec::test::linspace;
using otec::test::SyntheticSst;
using otec::test::TempDir;

namespace {

// 2 times × 3 lat × 4 lon, value = 100 t + 10 i + j, one NaN.
BoxField small_box() {
  BoxField b;
  b.lat = {-1, 0, 1};
  b.lon = {10, 11, 12, 13};
  b.dates = {{2000, 1, 1}, {2000, 2, 1}};
  for (int t = 0; t < 2; ++t) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 4; ++j) b.values.push_back(static_cast<float>(100 * t + 10 * i + j));
    }
  }
  b.values[0] = std::nanf("");  // t0, lat -1, lon 10
  return b;
}

}  // namespace

TEST_CASE("window features: mean, population std, min, max over valid cells", "[features]") {
  FeatureConfig f;
  f.window = {2, 2, 1, 1, 1, 1};
  f.min_valid_fraction = 0.5;
  RegimeStats stats;
  const auto samples = window_samples(small_box(), f, 4.0, stats);
  // 2 times × 2 lat starts × 3 lon starts.
  REQUIRE(samples.size() == 12);
  CHECK(stats.windows == 12);
  CHECK(stats.windows_dropped == 0);
  // First window: cells {NaN, 1, 10, 11} → valid {1, 10, 11}.
  const Sample& s = samples[0];
  CHECK(s.raw[0] == Approx(22.0 / 3.0));
  const double m = 22.0 / 3.0;
  CHECK(s.raw[1] == Approx(std::sqrt(((1 - m) * (1 - m) + (10 - m) * (10 - m) + (11 - m) * (11 - m)) / 3.0)));
  CHECK(s.raw[2] == 1.0);
  CHECK(s.raw[3] == 11.0);
  CHECK(s.lat == Approx(-0.5));
  CHECK(s.lon == Approx(10.5));
  CHECK(s.dt_hat == Approx((m - 4.0) / 40.0));
  // Time-major, then latitude, then longitude.
  CHECK(samples[1].lon == Approx(11.5));
  CHECK(samples[3].lat == Approx(0.5));
  CHECK(samples[6].time == CalendarDate{2000, 2, 1});
  CHECK(samples[6].raw[0] == Approx(100 + (0 + 1 + 10 + 11) / 4.0));
}

TEST_CASE("window strides, time windows and min_valid_fraction", "[features]") {
  FeatureConfig f;
  f.window = {3, 2, 2, 1, 2, 1};
  RegimeStats stats;
  auto samples = window_samples(small_box(), f, 0.0, stats);
  REQUIRE(samples.size() == 2);  // lon starts 0 and 2, one lat start, one time start
  CHECK(samples[0].raw[2] == 1.0);
  CHECK(samples[0].raw[3] == 121.0);

  f.window = {1, 1, 1, 1, 1, 1};
  f.min_valid_fraction = 1.0;
  RegimeStats strict;
  samples = window_samples(small_box(), f, 0.0, strict);
  CHECK(samples.size() == 23);
  CHECK(strict.windows_dropped == 1);
}

TEST_CASE("standardization: mean 0 and population std 1 on the fitted samples", "[features]") {
  std::vector<Sample> samples(4);
  for (int k = 0; k < 4; ++k) samples[static_cast<std::size_t>(k)].raw = {double(k), 2.0 * k, 5.0, -double(k)};
  const Standardization s = fit_standardization(samples);
  CHECK(s.mean[0] == Approx(1.5));
  CHECK(s.std[0] == Approx(std::sqrt(1.25)));
  CHECK(s.std[2] == 1.0);  // constant feature: left unscaled
  const Features z = s.apply(samples[3].raw);
  CHECK(z[0] == Approx(1.5 / std::sqrt(1.25)));
  CHECK(z[2] == 0.0);
}

namespace {

PipelineConfig synthetic_pipeline(const TempDir& dir) {
  SyntheticSst s;
  s.path = dir.file("sst.nc");
  s.lat = linspace(-4, 1, 9);
  s.lon = linspace(0, 1, 10);
  s.time = linspace(0, 31, 12);
  s.value = [](std::size_t t, std::size_t i, std::size_t j) {
    return 20.0 + static_cast<double>(t) * 0.5 + static_cast<double>(i) * 0.1 + static_cast<double>(j) * 0.01;
  };
  otec::test::write_synthetic_sst(s);
  PipelineConfig p;
  p.data.sst.files = s.path;
  p.features.window = {3, 3, 1, 1, 1, 1};
  RegimeConfig a;
  a.name = "A";
  a.region = {{-4, 0}, {0, 4}};
  RegimeConfig b;
  b.name = "B";
  b.region = {{0, 4}, {5, 9}};
  b.months = {6, 7};
  p.regimes = {a, b};
  return p;
}

}  // namespace

TEST_CASE("regimes: chronological split and the three standardization modes", "[features][regimes]") {
  TempDir dir;
  PipelineConfig p = synthetic_pipeline(dir);

  auto regimes = build_regimes(p);
  REQUIRE(regimes.size() == 2);
  // A: 5×5 cells → 3×3 windows per time step × 12 time steps.
  CHECK(regimes[0].train.size() + regimes[0].eval.size() == 108);
  CHECK(regimes[0].train.size() == 86);  // floor(0.8 × 108)
  CHECK_FALSE(regimes[0].eval.front().time < regimes[0].train.back().time);
  CHECK(regimes[0].train.front().time < regimes[0].eval.back().time);
  CHECK(regimes[1].train.size() + regimes[1].eval.size() == 18);  // June and July only
  CHECK(regimes[0].stats.mu_sst == Approx(20.0 + 5.5 * 0.5 + 0.2 + 0.02));

  // per_regime: each regime's train split has mean 0.
  for (const auto& r : regimes) {
    double sum = 0;
    for (const auto& s : r.train) sum += r.standardization.apply(s.raw)[0];
    CHECK(std::abs(sum / static_cast<double>(r.train.size())) < 1e-9);
  }
  p.features.standardize = "global";
  regimes = build_regimes(p);
  CHECK(regimes[1].standardization.mean == regimes[0].standardization.mean);
  CHECK(regimes[0].standardization.mean[0] == Approx(fit_standardization(regimes[0].train).mean[0]));
  p.features.standardize = "none";
  regimes = build_regimes(p);
  CHECK(regimes[1].standardization.apply(regimes[1].train[0].raw) == regimes[1].train[0].raw);

  p.split.train_fraction = 1.0;
  regimes = build_regimes(p);
  CHECK(regimes[0].train.size() == 108);
  CHECK(regimes[0].eval.size() == 108);
}

TEST_CASE("regimes that select nothing or too little fail naming the regime", "[features][regimes][errors]") {
  TempDir dir;
  PipelineConfig p = synthetic_pipeline(dir);
  SECTION("no grid cell in the box") {
    p.regimes[1].region = {{40, 50}, {0, 4}};
    CHECK_THROWS_WITH(build_regimes(p), Catch::StartsWith("regime B: region") && Catch::Contains("no grid cell"));
  }
  SECTION("no time step") {
    p.regimes[1].time_range = {"1990-01-01", "1990-12-31"};
    CHECK_THROWS_WITH(build_regimes(p), Catch::StartsWith("regime B:") && Catch::Contains("no time step"));
  }
  SECTION("too few samples for a split") {
    p.regimes[1].months = {6};
    p.regimes[1].region = {{0, 2}, {5, 7}};
    CHECK_THROWS_WITH(build_regimes(p), Catch::StartsWith("regime B: split leaves 0 train and 1 eval"));
  }
  SECTION("all cells missing") {
    SyntheticSst s;
    s.path = dir.file("land.nc");
    s.lat = {0, 1, 2};
    s.lon = {0, 1, 2};
    s.time = {0};
    s.fill_value = -999.0;
    s.value = [](std::size_t, std::size_t, std::size_t) { return std::nan(""); };
    otec::test::write_synthetic_sst(s);
    p.data.sst.files = s.path;
    p.regimes.resize(1);
    p.regimes[0].region = {{0, 2}, {0, 2}};
    CHECK_THROWS_WITH(build_regimes(p), Catch::Contains("regime A: selects no valid SST cell"));
  }
}

TEST_CASE("COADS climatology: the paper regimes have the μSST / σSST of the regimes table (docs/commands.md)",
          "[features][regimes][coads]") {
  const Config config = load_config(std::string(OTEC_SOURCE_DIR) + "/configs/paper.yaml");
  REQUIRE(std::filesystem::exists(config.pipeline.data.sst.files));
  const auto regimes = build_regimes(config.pipeline);
  REQUIRE(regimes.size() == 4);
  const double expected[4][2] = {{28.55, 0.75}, {26.11, 1.60}, {23.57, 2.32}, {25.00, 2.15}};
  for (std::size_t k = 0; k < 4; ++k) {
    INFO(regimes[k].config.name);
    CHECK(regimes[k].stats.mu_sst == Approx(expected[k][0]).margin(0.05));
    CHECK(regimes[k].stats.sigma_sst == Approx(expected[k][1]).margin(0.05));
  }
  CHECK(regimes[0].train.size() == 2124);
  CHECK(regimes[0].eval.size() == 532);
  CHECK(regimes[2].train.size() + regimes[2].eval.size() == 156);
}
