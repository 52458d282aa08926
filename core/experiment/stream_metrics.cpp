#include "core/experiment/stream_metrics.hpp"

#include <algorithm>

#include "core/experiment/continual_metrics.hpp"
#include "core/experiment/method_table.hpp"

namespace otec {

DetectionStats detection_stats(const RunResult& run, const ExperimentData::Protocol& protocol) {
  DetectionStats stats;
  if (run.tasks.size() < 2) return stats;
  stats.boundaries = run.tasks.size() - 1;
  std::vector<bool> found(stats.boundaries, false);
  double delay_sum = 0.0;
  for (const ConsolidationEvent& e : run.consolidations) {
    if (e.detected < 0) continue;
    ++stats.detections;
    // The boundary whose window holds the detection: the last B_j − transition at or before it.
    const long shifted = e.detected + protocol.transition_steps;
    const long j = shifted / protocol.steps_per_task - 1;
    if (j < 0 || j >= static_cast<long>(stats.boundaries) || found[static_cast<std::size_t>(j)]) {
      ++stats.false_alarms;
      continue;
    }
    found[static_cast<std::size_t>(j)] = true;
    ++stats.found;
    const double delay = static_cast<double>(e.detected - (j + 1) * protocol.steps_per_task);
    delay_sum += delay;
    stats.max_delay = stats.found == 1 ? delay : std::max(stats.max_delay, delay);
  }
  if (stats.found > 0) stats.mean_delay = delay_sum / static_cast<double>(stats.found);
  return stats;
}

bool consolidates(const RunSpec& spec) { return method_info(spec.method).hooks != nullptr; }

std::vector<CycleReturn> cycle_returns(const RunResult& run, const ExperimentData& data) {
  std::vector<CycleReturn> out;
  const auto passes = static_cast<std::size_t>(data.protocol.passes);
  if (passes < 2 || run.rewards.size() != run.tasks.size()) return out;
  const std::size_t per_cycle = run.tasks.size() / passes;
  for (std::size_t j = per_cycle; j < run.tasks.size(); ++j) {
    const std::size_t k = run.tasks[j];
    CycleReturn r;
    r.position = j;
    r.cycle = j / per_cycle + 1;
    const double before = run.rewards[j - per_cycle][k];
    r.forgetting = before - run.rewards[j - 1][k];
    const long start = static_cast<long>(j) * data.protocol.steps_per_task;
    for (const CurvePoint& point : run.curve) {
      if (point.task == j && point.rewards[k] >= before) {
        r.relearn_steps = static_cast<double>(point.step - start);
        break;
      }
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace otec
