// The non-stationary protocols' parts (docs/experiments.md): the training stream's gradual mixing and
// abrupt switches, the consolidation schedule's strengths, the change-point estimate, and
// detection and cyclic metrics on hand-made runs.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "core/cl/consolidation_schedule.hpp"
#include "core/cl/page_hinkley.hpp"
#include "core/common/rng.hpp"
#include "core/env/regime_stream.hpp"
#include "core/experiment/stream_metrics.hpp"

using namespace otec;

namespace {

// A split of `length` samples whose observation row 0 is the sample index and ΔT̂ is `dt`.
RegimeSplit numbered_split(const std::string& name, Eigen::Index length, double dt) {
  RegimeSplit s;
  s.regime = name;
  s.observations = Eigen::MatrixXf::Zero(4, length);
  for (Eigen::Index i = 0; i < length; ++i) {
    s.observations(0, i) = static_cast<float>(i);
    s.dt_hat.push_back(dt);
    s.warm.push_back(25.0);
    s.cold.push_back(4.5);
  }
  return s;
}

const float kAction[3] = {0.2F, -0.1F, 0.5F};

}  // namespace

TEST_CASE("gradual: the next regime's share rises linearly over the transition, each sequence continuing", "[stream]") {
  const std::vector<RegimeSplit> splits = {numbered_split("A", 20000, 0.5), numbered_split("B", 20000, 0.7)};
  const long n = 8000, t = 4000;
  RegimeStream stream(splits, EnvConfig{}, {{0, 1}, n, t}, Rng(11, 4));
  REQUIRE(stream.begin_task(0));
  stream.reset();
  for (long step = 0; step < 2 * n; ++step) {
    if (step == n) CHECK_FALSE(stream.begin_task(1));  // no reset at the boundary
    stream.step(kAction);
  }
  const auto& log = stream.log();
  REQUIRE(log.size() == static_cast<std::size_t>(2 * n));
  // Before the ramp only A; after the boundary only B.
  for (long step = 0; step < n - t; ++step) REQUIRE(log[static_cast<std::size_t>(step)].regime == 0);
  for (long step = n; step < 2 * n; ++step) REQUIRE(log[static_cast<std::size_t>(step)].regime == 1);
  // Windows of 400 steps of the ramp: the share of B against the mean ramp probability, within
  // four binomial standard deviations.
  for (long start = n - t; start < n; start += 400) {
    double expected = 0.0, seen = 0.0;
    for (long step = start; step < start + 400; ++step) {
      expected += stream.next_regime_probability(step);
      seen += log[static_cast<std::size_t>(step)].regime == 1 ? 1.0 : 0.0;
    }
    const double p = expected / 400.0;
    INFO("window from step " << start << ": expected share " << p << ", seen " << seen / 400.0);
    CHECK(std::abs(seen / 400.0 - p) <= 4.0 * std::sqrt(p * (1.0 - p) / 400.0) + 1e-9);
  }
  CHECK(stream.next_regime_probability(n - t - 1) == 0.0);
  CHECK(stream.next_regime_probability(n - t) == Approx(1.0 / (t + 1)));
  CHECK(stream.next_regime_probability(n - 1) == Approx(static_cast<double>(t) / (t + 1)));
  // Each regime's samples in order without a gap or a restart: B goes on from where the ramp left it.
  std::vector<long> next(2, 0);
  for (const auto& s : log) {
    REQUIRE(s.sample == static_cast<std::uint32_t>(next[s.regime]));
    ++next[s.regime];
  }
  CHECK(next[0] + next[1] == 2 * n);
}

TEST_CASE("an abrupt stream serves exactly what OtecEnv serves, truncation and reset included", "[stream]") {
  const std::vector<RegimeSplit> splits = {numbered_split("A", 37, 0.6)};
  RegimeStream stream(splits, EnvConfig{}, {{0}, 100, 0}, Rng(1, 4));
  OtecEnv env(splits[0], EnvConfig{});
  REQUIRE(stream.begin_task(0));
  const float* a = stream.reset();
  const float* b = env.reset();
  for (int step = 0; step < 100; ++step) {
    REQUIRE(a[0] == b[0]);
    const StepResult x = stream.step(kAction), y = env.step(kAction);
    REQUIRE(x.reward == y.reward);
    REQUIRE(x.truncated == y.truncated);
    REQUIRE(x.observation[0] == y.observation[0]);
    a = x.truncated ? stream.reset() : x.observation;
    b = y.truncated ? env.reset() : y.observation;
  }
}

TEST_CASE("a stream restored from its state serves the same samples", "[stream]") {
  const std::vector<RegimeSplit> splits = {numbered_split("A", 500, 0.5), numbered_split("B", 500, 0.7)};
  RegimeStream whole(splits, EnvConfig{}, {{0, 1}, 300, 200}, Rng(5, 4));
  whole.begin_task(0);
  whole.reset();
  for (int i = 0; i < 150; ++i) whole.step(kAction);
  RegimeStream resumed(splits, EnvConfig{}, {{0, 1}, 300, 200}, Rng(99, 4));
  resumed.restore(whole.state());
  whole.clear_log();
  for (int i = 0; i < 300; ++i) whole.step(kAction), resumed.step(kAction);
  REQUIRE(resumed.log().size() == whole.log().size());
  for (std::size_t i = 0; i < whole.log().size(); ++i) {
    CHECK(resumed.log()[i].regime == whole.log()[i].regime);
    CHECK(resumed.log()[i].sample == whole.log()[i].sample);
  }
  CHECK_THROWS_AS(resumed.restore("3 0 0 -1 7"), std::invalid_argument);
}

TEST_CASE("the shift schedule: λ·W1/mean W1 at known boundaries, the configured λ when all distances agree",
          "[schedule]") {
  ConsolidationConfig config;
  config.lambda_schedule = "shift";
  ConsolidationSchedule schedule(config, 300.0, {1.0, 2.0, 3.0});
  const double s1 = schedule.consolidate(100, 0), s2 = schedule.consolidate(200, 1), s3 = schedule.consolidate(300, 2);
  CHECK(s1 == Approx(150.0));
  CHECK(s2 == Approx(300.0));
  CHECK(s3 == Approx(450.0));
  CHECK((s1 + s2 + s3) / 3.0 == Approx(300.0));  // the mean strength is the configured one
  CHECK(schedule.consolidate(400, 3) == s3);     // after the last task nothing follows: unchanged
  ConsolidationSchedule equal(config, 0.1, {0.3, 0.3, 0.3});
  for (std::size_t j = 0; j < 3; ++j) CHECK(equal.consolidate(static_cast<long>(j + 1) * 100, j) == 0.1);
  ConsolidationConfig constant;
  ConsolidationSchedule fixed(constant, 0.1, {});
  CHECK(fixed.consolidate(100, 0) == 0.1);
  CHECK(std::isnan(fixed.events().front().w1));
}

TEST_CASE("interval and detected schedules: due when they should be, windows around the change point", "[schedule]") {
  ConsolidationConfig interval;
  interval.consolidate = "interval";
  interval.consolidate_every = 256;
  ConsolidationSchedule every(interval, 1.0, {});
  CHECK_FALSE(every.due(255));
  CHECK(every.due(256));
  every.consolidate(256, 0);
  CHECK_FALSE(every.due(500));
  CHECK(every.due(512));

  ConsolidationConfig detected;
  detected.consolidate = "detected";
  detected.lambda_schedule = "shift";
  detected.detector = {0.05, 5.0, 100};
  ConsolidationSchedule detector(detected, 2.0, {});
  // Noise-free levels, so the change point is exact (noisy series: the Page–Hinkley test case).
  long step = 0;
  for (int i = 0; i < 500; ++i) detector.observe(++step, 28.0, 0.5);
  CHECK_FALSE(detector.due(step));
  for (int i = 0; i < 20; ++i) detector.observe(++step, 25.0, 0.8);
  REQUIRE(detector.due(step));
  CHECK(detector.consolidate(step, 0) == 2.0);  // the first distance is its own mean
  const ConsolidationEvent& e = detector.events().front();
  CHECK(e.detected == 502);  // the second cooler sample takes the drop past the threshold 5
  // The change point splits the ΔT̂ values cleanly: 0.5 before, 0.8 after.
  CHECK(e.w1 == Approx(0.3));
  CHECK_FALSE(detector.due(step));
  // State round trip: the same strengths and events.
  ConsolidationSchedule copy(detected, 2.0, {});
  copy.restore(detector.state());
  CHECK(copy.state() == detector.state());
  CHECK_THROWS_AS(copy.restore("0x1p+0 nonsense"), std::invalid_argument);
}

TEST_CASE("Page–Hinkley estimates where the change began", "[detector]") {
  Rng rng(9);
  PageHinkley detector(0.05, 5.0, 100);
  int alarm = -1;
  for (int t = 0; t < 1200 && alarm < 0; ++t) {
    if (detector.observe((t < 1000 ? 28.0 : 26.5) + 0.1 * rng.normal())) alarm = t;
  }
  REQUIRE(alarm >= 1000);
  const int change = alarm - static_cast<int>(detector.change_lag()) + 1;  // first sample after the change
  CHECK(change >= 995);
  CHECK(change <= 1001);
}

TEST_CASE("detections against the true boundaries: delays, misses and false alarms", "[stream]") {
  RunResult run;
  run.tasks = {0, 1, 2, 3};
  const ExperimentData::Protocol abrupt{true, 1, 1000, 0, true};
  for (long d : {300L, 1010L, 1200L, 3040L}) run.consolidations.push_back({d + 5, 0, d, 0.0, 1.0});
  run.consolidations.push_back({1500, 1, -1, 0.0, 1.0});  // not a detection: ignored
  const DetectionStats s = detection_stats(run, abrupt);
  CHECK(s.detections == 4);
  CHECK(s.boundaries == 3);
  CHECK(s.found == 2);  // 1000 at 1010, 3000 at 3040; nothing in [2000, 3000): 2000 missed
  CHECK(s.missed() == 1);
  CHECK(s.false_alarms == 2);  // 300 (before any boundary) and 1200 (1000 already found)
  CHECK(s.mean_delay == Approx(25.0));
  CHECK(s.max_delay == Approx(40.0));
  // A gradual transition of 100 steps opens each boundary's window 100 steps early.
  RunResult early;
  early.tasks = run.tasks;
  for (long d : {950L, 2950L}) early.consolidations.push_back({d + 5, 0, d, 0.0, 1.0});
  const DetectionStats g = detection_stats(early, {true, 1, 1000, 100, true});
  CHECK(g.found == 2);
  CHECK(g.false_alarms == 0);
  CHECK(g.mean_delay == Approx(-50.0));
  CHECK(detection_stats(early, abrupt).false_alarms == 1);  // abrupt: 950 comes before the first boundary
}

TEST_CASE("cyclic returns: forgetting since the previous visit and the steps to get back to it", "[stream]") {
  ExperimentData data;
  data.protocol = {true, 2, 100, 0, false};
  RunResult run;
  run.tasks = {0, 1, 0, 1};
  run.rewards = {{0.5, 0.1}, {0.2, 0.6}, {0.55, 0.3}, {0.4, 0.5}};
  // During task 2 (regime 0, steps 200..300) R on regime 0 climbs back past 0.5 at step 260.
  run.curve = {{2, 220, {0.3, 0.0}}, {2, 260, {0.51, 0.0}}, {2, 300, {0.55, 0.0}}, {3, 350, {0.0, 0.4}}};
  const auto r = cycle_returns(run, data);
  REQUIRE(r.size() == 2);
  CHECK(r[0].cycle == 2);
  CHECK(r[0].forgetting == Approx(0.5 - 0.2));
  CHECK(r[0].relearn_steps == 60.0);
  CHECK(r[1].forgetting == Approx(0.6 - 0.3));
  CHECK(std::isnan(r[1].relearn_steps));  // 0.4 never reached 0.6 within the task
}
