#pragma once
// Continual World's metrics on normalized scores s(R) = (R − R_random)/(R_oracle − R_random)
// (docs/methods.md), beside Part I's: average performance, normalized forgetting, backward transfer
// and forward transfer against the single-task reference of the same seed.
#include <string>
#include <vector>

#include "core/experiment/protocol.hpp"

namespace otec {

// One task of one run. NaN where a figure is not defined: forgetting for the last task,
// everything AUC-based without a single-task reference (or without learning-curve points).
struct TaskTransfer {
  double forgetting_normalized;  // s(R[k][k]) − s(R[last][k])
  double auc;                    // mean s on task k over the curve points of its own training
  double auc_clipped;            // the same with each s clipped to [0, 1]
  double auc_reference;          // AUC_k^b: the single_task run of the same seed
  double auc_reference_clipped;
  double auc_diff;          // auc − auc_reference (unclipped)
  double forward_transfer;  // FT_k = (AUC_k − AUC_k^b)/(1 − AUC_k^b), clipped AUCs
};

struct ContinualMetrics {
  // A = mean over tasks of s(R[last][k]); for single_task, whose agents do not carry over,
  // each task's own agent: mean over tasks of s(R[k][k]).
  double average_performance = 0.0;
  std::vector<TaskTransfer> tasks;          // per task, in training order (empty for references)
  double mean_forgetting_normalized = 0.0;  // NaN for references
  double backward_transfer = 0.0;           // −mean normalized forgetting; NaN for references
  double mean_forward_transfer = 0.0;       // over the tasks where FT is defined; NaN if none
  double mean_auc_diff = 0.0;
  // "single_task" when the reference of the seed was found, "missing" when it was not,
  // "n/a" for the references themselves.
  std::string reference;
};

// Whether a method is not one of the references (single_task, multitask): the kinds whose runs
// have forgetting and forward transfer of their own.
bool is_sequential(const std::string& method);

// FT_k from the two (clipped) AUCs; NaN when the reference is perfect (AUC_k^b = 1) or either is NaN.
double forward_transfer(double auc, double auc_reference);

// Mean normalized score on the regime of training task `task` over the curve points taken
// while that task trained, each clipped to [0, 1] if `clip`; NaN when there are none.
double task_auc(const RunResult& run, std::size_t task, const ExperimentData& data, bool clip);

// The single_task run of `seed` among `runs`, or nullptr.
const RunResult* single_task_reference(const std::vector<RunResult>& runs, int seed);

// `reference` is the single_task run of the same seed (nullptr: none in the results).
ContinualMetrics continual_metrics(const RunResult& run, const RunResult* reference, const ExperimentData& data);

// "" when every sequential run has its reference; otherwise one sentence naming the seeds
// whose forward transfer could not be computed and what to add.
std::string missing_reference_note(const std::vector<RunResult>& runs);

}  // namespace otec
