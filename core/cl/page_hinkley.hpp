#pragma once
// The Page–Hinkley change detector (docs/experiments.md, `consolidate: detected`): it watches a stream
// (the raw window-mean SST of the observed samples) and fires when its mean has moved, up or
// down, by more than `delta` per step for long enough that the cumulative deviation exceeds
// `threshold`. After firing it starts afresh, and it stays quiet for `min_gap` observations.
#include <cstdint>

namespace otec {

struct PageHinkleyState {
  std::int64_t count = 0;                       // observations since the last restart
  double mean = 0.0;                            // their running mean
  double up = 0.0, up_min = 0.0;                // m_t = Σ (x − x̄ − δ) and its minimum (a rise)
  double down = 0.0, down_max = 0.0;            // Σ (x − x̄ + δ) and its maximum (a fall)
  std::int64_t since_alarm = -1;                // observations since the last alarm; −1 before any
  std::int64_t up_min_at = 0, down_max_at = 0;  // the counts at which those extremes were reached
};

class PageHinkley {
 public:
  PageHinkley(double delta, double threshold, std::int64_t min_gap)
      : delta_(delta), threshold_(threshold), min_gap_(min_gap) {}
  // Adds one observation; true when it completes a detected change (the detector then restarts).
  bool observe(double x);
  // After an alarm: how many observations, the alarm's included, followed the estimated change
  // point (where the cumulative deviation of the side that fired had its extreme).
  std::int64_t change_lag() const { return change_lag_; }
  const PageHinkleyState& state() const { return state_; }
  void restore(const PageHinkleyState& state) { state_ = state; }

 private:
  double delta_, threshold_;
  std::int64_t min_gap_;
  PageHinkleyState state_;
  std::int64_t change_lag_ = 0;
};

}  // namespace otec
