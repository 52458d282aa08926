// The building blocks of the non-stationary protocols (docs/experiments.md): the Page–Hinkley change
// detector on hand-made series with known change points, and the 1-D Wasserstein distance on
// hand-made distributions.
#include <catch2/catch.hpp>
#include <stdexcept>
#include <vector>

#include "core/cl/page_hinkley.hpp"
#include "core/cl/wasserstein.hpp"
#include "core/common/rng.hpp"

using namespace otec;

namespace {

// Indices at which the detector fires on `series`.
std::vector<std::size_t> alarms(PageHinkley detector, const std::vector<double>& series) {
  std::vector<std::size_t> out;
  for (std::size_t t = 0; t < series.size(); ++t) {
    if (detector.observe(series[t])) out.push_back(t);
  }
  return out;
}

// `n` noisy values around `level` (σ = 0.1), from a fixed seed.
void append(std::vector<double>& series, double level, std::size_t n, Rng& rng) {
  for (std::size_t i = 0; i < n; ++i) series.push_back(level + 0.1 * rng.normal());
}

}  // namespace

TEST_CASE("Page–Hinkley fires soon after a shift of the mean, up or down, and not before", "[detector]") {
  Rng rng(7);
  std::vector<double> series;
  append(series, 28.0, 1000, rng);  // a warm regime, then 2 °C cooler, then back
  append(series, 26.0, 1000, rng);
  append(series, 28.0, 1000, rng);
  const auto fired = alarms(PageHinkley(0.05, 5.0, 200), series);
  REQUIRE(fired.size() == 2);
  // A 2 °C step accumulates about 2 per step beyond δ: the threshold 5 is crossed within a few.
  CHECK(fired[0] >= 1000);
  CHECK(fired[0] <= 1000 + 10);
  CHECK(fired[1] >= 2000);
  CHECK(fired[1] <= 2000 + 10);
}

TEST_CASE("Page–Hinkley stays quiet on a stationary series and within min_gap of an alarm", "[detector]") {
  Rng rng(11);
  std::vector<double> flat;
  append(flat, 25.0, 20000, rng);
  CHECK(alarms(PageHinkley(0.05, 5.0, 200), flat).empty());
  // Two shifts 50 steps apart: the second falls within min_gap = 200 of the first.
  std::vector<double> close;
  append(close, 25.0, 500, rng);
  append(close, 27.0, 50, rng);
  append(close, 29.0, 500, rng);
  const auto gap = alarms(PageHinkley(0.05, 5.0, 200), close);
  REQUIRE(!gap.empty());
  CHECK(gap.front() >= 500);
  CHECK(gap.front() <= 510);
  for (std::size_t k = 1; k < gap.size(); ++k) CHECK(gap[k] - gap[k - 1] >= 200);
  // A drift slower than δ per step is tolerated.
  std::vector<double> slow;
  for (int t = 0; t < 400; ++t) slow.push_back(25.0 + 0.0001 * t);
  CHECK(alarms(PageHinkley(0.05, 5.0, 200), slow).empty());
}

TEST_CASE("Page–Hinkley resumes from its state to the same alarms", "[detector]") {
  Rng rng(3);
  std::vector<double> series;
  append(series, 20.0, 300, rng);
  append(series, 22.0, 300, rng);
  PageHinkley whole(0.05, 5.0, 100), first(0.05, 5.0, 100);
  std::vector<std::size_t> a, b;
  for (std::size_t t = 0; t < series.size(); ++t) {
    if (whole.observe(series[t])) a.push_back(t);
  }
  for (std::size_t t = 0; t < 320; ++t) {
    if (first.observe(series[t])) b.push_back(t);
  }
  PageHinkley second(0.05, 5.0, 100);
  second.restore(first.state());
  for (std::size_t t = 320; t < series.size(); ++t) {
    if (second.observe(series[t])) b.push_back(t);
  }
  CHECK(a == b);
  CHECK(!a.empty());
}

TEST_CASE("W1 between hand-made distributions", "[wasserstein]") {
  CHECK(wasserstein_1d({0, 1}, {1, 0}) == 0.0);
  CHECK(wasserstein_1d({0}, {3}) == 3.0);
  CHECK(wasserstein_1d({1, 2, 4}, {3, 4, 6}) == Approx(2.0));  // a shift by 2
  CHECK(wasserstein_1d({0, 0, 1}, {0, 1, 1}) == Approx(1.0 / 3.0));
  CHECK(wasserstein_1d({0, 2}, {1}) == Approx(1.0));  // sizes differ: mass ½ moves 1 each way
  // |F_a − F_b| = 0.05, 0.10, 0.15 on [0,1), [1,2), [2,3), then 0.2 over [3, 100): 0.3 + 19.4.
  CHECK(wasserstein_1d({0, 1, 2, 3}, {0, 1, 2, 3, 100}) == Approx(19.7));
  CHECK(wasserstein_1d({5, 1, 3}, {2}) == wasserstein_1d({2}, {1, 3, 5}));  // symmetric, order-free
  CHECK_THROWS_AS(wasserstein_1d({}, {1}), std::invalid_argument);
}
