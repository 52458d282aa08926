// Forgetting, stability–plasticity and the statistics, on hand-made matrices.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "core/experiment/metrics.hpp"

using namespace otec;

TEST_CASE("metrics of a hand-made 4 × 4 evaluation matrix", "[metrics]") {
  const std::vector<std::vector<double>> r = {
      {0.50, 0.00, 0.10, -0.60},
      {0.40, 0.01, 0.20, -0.50},
      {0.30, -0.02, 0.35, -0.40},
      {0.20, -0.05, 0.15, -0.10},
  };
  const RunMetrics m = compute_metrics(r, {0, 1, 2, 3}, 0.5);
  REQUIRE(m.forgetting.size() == 3);
  CHECK(m.forgetting[0] == Approx(0.50 - 0.20));
  CHECK(m.forgetting[1] == Approx(0.01 + 0.05));
  CHECK(m.forgetting[2] == Approx(0.35 - 0.15));
  CHECK(m.stability == Approx(0.20));
  CHECK(m.plasticity == Approx(-0.10));
  CHECK(m.j_sp == Approx(0.05));
  CHECK(m.avg_final == Approx((0.20 - 0.05 + 0.15 - 0.10) / 4));
  CHECK(m.mean_forgetting == Approx((0.30 + 0.06 + 0.20) / 3));
  const RunMetrics weighted = compute_metrics(r, {0, 1, 2, 3}, 0.8);
  CHECK(weighted.j_sp == Approx(0.8 * 0.20 + 0.2 * -0.10));
  // A task order other than the regime order: T3 then T1.
  const std::vector<std::vector<double>> two = {{0.1, 0.0, 0.9, 0.0}, {0.7, 0.0, 0.4, 0.0}};
  const RunMetrics swapped = compute_metrics(two, {2, 0}, 0.5);
  CHECK(swapped.forgetting == std::vector<double>{0.9 - 0.4});
  CHECK(swapped.stability == Approx(0.4));
  CHECK(swapped.plasticity == Approx(0.7));
}

TEST_CASE("mean ± sample std over seeds", "[metrics]") {
  const Summary s = summarize({1, 2, 3, 4, 5});
  CHECK(s.mean == 3.0);
  CHECK(s.std == Approx(std::sqrt(2.5)));
  CHECK(s.n == 5);
  CHECK(summarize({7}).std == 0.0);
  CHECK(summarize({}).n == 0);
}

TEST_CASE("Student t and Welch's test p-values", "[metrics][stats]") {
  // ν = 1 is the Cauchy distribution: p = 1 − (2/π)·atan|t|.
  for (double t : {0.3, 1.0, 4.0}) CHECK(student_t_two_sided_p(t, 1.0) == Approx(1 - 2 / M_PI * std::atan(t)));
  // ν = 2 in closed form: p = 1 − |t|/√(2 + t²).
  for (double t : {0.5, 2.0, 9.0}) CHECK(student_t_two_sided_p(t, 2.0) == Approx(1 - t / std::sqrt(2 + t * t)));
  // The 97.5 % quantile of t with 8 degrees of freedom is 2.306004.
  CHECK(student_t_two_sided_p(2.306004, 8.0) == Approx(0.05).epsilon(1e-5));
  CHECK(student_t_two_sided_p(0.0, 5.0) == Approx(1.0));
  // Equal sizes and variances make Welch's ν = 2(n − 1): here t = −3/√(2·2.5/5) = −3, ν = 8.
  const double p = welch_t_test_p({1, 2, 3, 4, 5}, {4, 5, 6, 7, 8});
  CHECK(p == Approx(student_t_two_sided_p(3.0, 8.0)));
  CHECK(p < 0.05);
  CHECK(std::isnan(welch_t_test_p({1}, {2, 3})));
  CHECK(std::isnan(welch_t_test_p({1, 1}, {1, 1})));
}

TEST_CASE("Holm's correction multiplies the i-th smallest p by m − i + 1 and keeps the order", "[metrics][stats]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Sorted: 0.005 × 4 = 0.02, 0.01 × 3 = 0.03, 0.03 × 2 = 0.06, 0.04 × 1 = 0.04 → raised to 0.06.
  const std::vector<double> adjusted = holm_adjusted({0.01, 0.04, nan, 0.03, 0.005});
  CHECK(adjusted[0] == Approx(0.03));
  CHECK(adjusted[1] == Approx(0.06));
  CHECK(std::isnan(adjusted[2]));  // not a test: not counted in m
  CHECK(adjusted[3] == Approx(0.06));
  CHECK(adjusted[4] == Approx(0.02));
  CHECK(holm_adjusted({0.6, 0.7}) == std::vector<double>{1.0, 1.0});  // capped at 1
  CHECK(holm_adjusted({}).empty());
}

TEST_CASE("quantiles interpolate between order statistics as numpy's default does", "[metrics][bootstrap]") {
  const std::vector<double> sorted = {1, 2, 3, 4};
  CHECK(sorted_quantile(sorted, 0.0) == 1.0);
  CHECK(sorted_quantile(sorted, 0.5) == Approx(2.5));
  CHECK(sorted_quantile(sorted, 0.05) == Approx(1.15));
  CHECK(sorted_quantile(sorted, 1.0) == 4.0);
  CHECK(std::isnan(sorted_quantile({}, 0.5)));
}

TEST_CASE("the percentile bootstrap of the mean on hand-made seeds", "[metrics][bootstrap]") {
  SECTION("equal values: the interval is the value") {
    const Interval ci = bootstrap_interval({0.3, 0.3, 0.3});
    CHECK(ci.low == 0.3);
    CHECK(ci.high == 0.3);
  }
  SECTION("a single seed: its value") {
    const Interval ci = bootstrap_interval({-1.5});
    CHECK(ci.low == -1.5);
    CHECK(ci.high == -1.5);
  }
  SECTION("no values: NaN bounds") { CHECK(std::isnan(bootstrap_interval({}).low)); }
  SECTION("one 1 among five 0s: the resampled count of ones is Binomial(5, 0.2)") {
    // P(mean = 0) = 0.33 > 5 %, P(mean ≤ 0.4) = 0.942 < 95 % < P(mean ≤ 0.6) = 0.993.
    const Interval ci = bootstrap_interval({0, 0, 1, 0, 0});
    CHECK(ci.low == 0.0);
    CHECK(ci.high == Approx(0.6));
  }
  SECTION("many seeds: mean ± 1.645 standard errors of the plug-in distribution") {
    std::vector<double> values;
    for (int i = 0; i < 100; ++i) values.push_back(static_cast<double>(i) / 99.0);
    const Summary s = summarize(values);
    const double n = static_cast<double>(values.size());
    const double se = s.std * std::sqrt((n - 1.0) / n) / std::sqrt(n);
    const Interval ci = bootstrap_interval(values);
    CHECK(ci.high - ci.low == Approx(2.0 * 1.6449 * se).epsilon(0.08));
    CHECK((ci.low + ci.high) / 2.0 == Approx(s.mean).margin(0.2 * se));
    // Another level and the fixed seed.
    const Interval wide = bootstrap_interval(values, 0.99);
    CHECK(wide.high - wide.low == Approx(2.0 * 2.5758 * se).epsilon(0.08));
    const Interval again = bootstrap_interval(values);
    CHECK(again.low == ci.low);
    CHECK(again.high == ci.high);
    CHECK(bootstrap_interval(values, 0.9, 4000, 7).low != ci.low);
  }
}
