// Continual World's metrics (docs/methods.md) on hand-made runs: A, normalized forgetting, backward
// transfer and forward transfer against the single-task reference, clipped and unclipped.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/experiment/continual_metrics.hpp"

using namespace otec;

namespace {

// Two regimes; s(R) = R / oracle since the random reward is 0.
ExperimentData two_regimes() {
  ExperimentData data;
  data.oracle_eval = {1.0, 2.0};
  data.random_eval = {0.0, 0.0};
  return data;
}

RunResult run(const std::string& method, int seed, std::vector<std::vector<double>> rewards,
              std::vector<CurvePoint> curve) {
  RunResult r;
  r.spec = {method, 0.0, seed};
  r.tasks = {0, 1};
  r.rewards = std::move(rewards);
  r.curve = std::move(curve);
  return r;
}

}  // namespace

TEST_CASE("FT_k = (AUC_k − AUC_k^b) / (1 − AUC_k^b)", "[metrics][transfer]") {
  CHECK(forward_transfer(0.6, 0.5) == Approx(0.2));
  CHECK(forward_transfer(0.5, 0.5) == 0.0);
  CHECK(forward_transfer(0.3, 0.5) == Approx(-0.4));
  CHECK(forward_transfer(0.0, 0.0) == 0.0);
  CHECK(std::isnan(forward_transfer(0.9, 1.0)));  // a perfect reference leaves nothing to transfer
  CHECK(std::isnan(forward_transfer(std::nan(""), 0.5)));
}

TEST_CASE("continual metrics of a hand-made run and its single-task reference", "[metrics][transfer]") {
  const ExperimentData data = two_regimes();
  // Task 0 (regime 0): s = 0.2, 0.6 during its training. Task 1 (regime 1): s = 0.5, 1.5.
  const RunResult ppo = run("ppo", 7, {{0.8, 0.4}, {0.5, 1.6}},
                            {{0, 32, {0.2, 0.0}}, {0, 64, {0.6, 0.0}}, {1, 96, {0.0, 1.0}}, {1, 128, {0.0, 3.0}}});
  // The reference: the same first task (same seed, fresh agent), s = −0.5, 0.5 on task 1.
  const RunResult single = run("single_task", 7, {{0.9, 0.0}, {0.0, 1.0}},
                               {{0, 32, {0.2, 0.0}}, {0, 64, {0.6, 0.0}}, {1, 96, {0.0, -1.0}}, {1, 128, {0.0, 1.0}}});
  const std::vector<RunResult> runs = {ppo, single};
  REQUIRE(single_task_reference(runs, 7) == &runs[1]);
  CHECK(single_task_reference(runs, 8) == nullptr);

  const ContinualMetrics m = continual_metrics(ppo, &single, data);
  CHECK(m.reference == "single_task");
  CHECK(m.average_performance == Approx((0.5 + 0.8) / 2));
  REQUIRE(m.tasks.size() == 2);
  CHECK(m.tasks[0].forgetting_normalized == Approx(0.8 - 0.5));
  CHECK(std::isnan(m.tasks[1].forgetting_normalized));
  CHECK(m.mean_forgetting_normalized == Approx(0.3));
  CHECK(m.backward_transfer == Approx(-0.3));
  // Task 0 trained exactly as the reference did: no transfer.
  CHECK(m.tasks[0].auc == Approx(0.4));
  CHECK(m.tasks[0].forward_transfer == 0.0);
  // Task 1: AUC 1.0 (clipped 0.75) against the reference's 0.0 (clipped 0.25).
  CHECK(m.tasks[1].auc == Approx(1.0));
  CHECK(m.tasks[1].auc_clipped == Approx(0.75));
  CHECK(m.tasks[1].auc_reference == Approx(0.0));
  CHECK(m.tasks[1].auc_reference_clipped == Approx(0.25));
  CHECK(m.tasks[1].auc_diff == Approx(1.0));
  CHECK(m.tasks[1].forward_transfer == Approx((0.75 - 0.25) / (1 - 0.25)));
  CHECK(m.mean_forward_transfer == Approx((0.0 + 2.0 / 3.0) / 2));
  CHECK(m.mean_auc_diff == Approx(0.5));

  SECTION("without the reference: A and forgetting, no transfer, and a note naming the seed") {
    const ContinualMetrics alone = continual_metrics(ppo, nullptr, data);
    CHECK(alone.reference == "missing");
    CHECK(alone.average_performance == m.average_performance);
    CHECK(alone.backward_transfer == m.backward_transfer);
    CHECK(std::isnan(alone.tasks[1].forward_transfer));
    CHECK(std::isnan(alone.mean_forward_transfer));
    CHECK(missing_reference_note({ppo}).find("seed 7:") != std::string::npos);
    CHECK(missing_reference_note(runs).empty());
  }
  SECTION("the references: A of each task's own agent for single_task, no forgetting or transfer") {
    const ContinualMetrics ref = continual_metrics(single, nullptr, data);
    CHECK(ref.reference == "n/a");
    CHECK(ref.average_performance == Approx((0.9 + 0.5) / 2));
    CHECK(ref.tasks.empty());
    CHECK(std::isnan(ref.backward_transfer));
    const ContinualMetrics joint = continual_metrics(run("multitask", 7, {{0.1, 0.1}, {0.7, 1.0}}, {}), nullptr, data);
    CHECK(joint.average_performance == Approx((0.7 + 0.5) / 2));
    CHECK(std::isnan(joint.mean_forward_transfer));
  }
  SECTION("a reference trained in another order is matched by regime") {
    RunResult swapped = single;
    swapped.tasks = {1, 0};
    for (auto& point : swapped.curve) point.task = 1 - point.task;
    const ContinualMetrics by_regime = continual_metrics(ppo, &swapped, data);
    CHECK(by_regime.tasks[1].forward_transfer == Approx(2.0 / 3.0));
  }
}
