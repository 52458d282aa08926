#pragma once
// What the non-stationary protocols measure beyond R (docs/experiments.md): how a detector's
// consolidations line up with the true task boundaries, and under `cyclic` what each task
// lost between its visits and how long it took to get it back.
#include <limits>
#include <vector>

#include "core/experiment/protocol.hpp"

namespace otec {

// Detections against the true boundaries B_j = (j + 1)·steps_per_task (j < tasks − 1): the
// first detection in [B_j − transition, B_{j+1} − transition) finds boundary j with delay
// detection − B_j (negative inside a gradual transition); every other detection is a false alarm.
struct DetectionStats {
  std::size_t detections = 0, boundaries = 0, found = 0, false_alarms = 0;
  double mean_delay = std::numeric_limits<double>::quiet_NaN();  // env steps, over the boundaries found
  double max_delay = std::numeric_limits<double>::quiet_NaN();
  std::size_t missed() const { return boundaries - found; }
};
DetectionStats detection_stats(const RunResult& run, const ExperimentData::Protocol& protocol);
// Whether a run's method has hooks that consolidate (not PPO, not the references):
// under `consolidate: detected` its detections are scored, none found being all boundaries missed.
bool consolidates(const RunSpec& spec);

// Task position j of cycle c ≥ 2 against its previous visit j − K: forgetting = R[j−K][k] −
// R[j−1][k] (k its regime: what the tasks in between cost), and the env steps into task j
// until the first learning-curve evaluation with R on k back at R[j−K][k] (NaN: not within the task).
struct CycleReturn {
  std::size_t position = 0, cycle = 0;
  double forgetting = 0.0;
  double relearn_steps = std::numeric_limits<double>::quiet_NaN();
};
std::vector<CycleReturn> cycle_returns(const RunResult& run, const ExperimentData& data);

}  // namespace otec
