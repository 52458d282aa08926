#pragma once
// When a run's method consolidates and at what strength (docs/experiments.md, `cl`): at the known
// task ends, when the Page–Hinkley test on the served samples' raw SST fires (at the end of
// that rollout: PPO updates per rollout), or every `consolidate_every` env steps; at λ, or at
// λ·W1/mean W1 (`lambda_schedule: shift`), W1 the Wasserstein distance between the ΔT̂ of the
// regime left and the one entered — the consecutive tasks' train splits at known boundaries,
// the samples before and after the estimated change point for a detection, the two latest
// intervals for `interval`. Known boundaries know every W1 ahead, so their mean is exact;
// online, the mean runs over the distances measured so far. All distances equal: exactly λ.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/cl/consolidation_config.hpp"
#include "core/cl/page_hinkley.hpp"

namespace otec {

struct ConsolidationEvent {
  long step = 0;         // env steps of the run when the method consolidated (a rollout's end)
  std::size_t task = 0;  // the task (position in training order) being trained then
  long detected = -1;    // the env step at which the detector fired; −1: not a detection
  double w1 = std::numeric_limits<double>::quiet_NaN();  // the distance behind the strength that follows
  double strength = 0.0;                                 // λ in force from here on
};

class ConsolidationSchedule {
 public:
  // `boundary_w1[j]`: W1 between the train ΔT̂ of tasks j and j + 1 (used at known boundaries).
  ConsolidationSchedule(const ConsolidationConfig& config, double lambda, std::vector<double> boundary_w1);

  // One served sample, in stream order: the run's env step (1-based), raw SST, ΔT̂.
  void observe(long step, double sst, double dt_hat);
  // After a rollout that ends at run step `step` (detections and intervals).
  bool due(long step) const;
  // Records a consolidation at `step` in `task`; returns the strength for what follows.
  double consolidate(long step, std::size_t task);

  double strength() const { return strength_; }
  const std::vector<ConsolidationEvent>& events() const { return events_; }
  // Everything a resumed run needs, as text (exact: hexadecimal floats); restore() throws
  // std::invalid_argument on text that is not one.
  std::string state() const;
  void restore(const std::string& text);

 private:
  double scaled(double w1);  // λ·w1/mean, recording w1 in the online mean

  ConsolidationConfig config_;
  double lambda_, strength_;
  std::vector<double> boundary_w1_;
  PageHinkley detector_;
  long pending_detection_ = -1;                     // the step of a detection not yet consolidated
  long pending_change_ = 0;                         // where its change point falls in segment_
  long last_consolidation_ = 0;                     // run step of the latest consolidation
  std::vector<double> distances_;                   // online W1 so far
  std::vector<double> segment_, previous_segment_;  // ΔT̂ since the latest consolidation, and before it
  std::vector<ConsolidationEvent> events_;
};

}  // namespace otec
