#include "core/cl/task_sample.hpp"

#include <algorithm>

#include "core/cl/quadratic_penalty.hpp"
#include "core/common/errors.hpp"
#include "core/rl/ppo_agent.hpp"

namespace otec {

TaskSampleMode parse_task_sample_mode(const std::string& name) {
  if (name == "reservoir") return TaskSampleMode::reservoir;
  if (name == "final_rollout") return TaskSampleMode::final_rollout;
  throw InputError("cl.task_sample: '" + name + "' is not reservoir or final_rollout");
}

TransitionBatch replay_sample(const ReplayBuffer& replay, Eigen::Index count, Rng& rng) {
  TransitionBatch batch(replay.observation_size(), replay.action_size(), replay.size() > 0 ? count : 0);
  if (replay.size() > 0) replay.sample(rng, batch);
  return batch;
}

TaskSample::TaskSample(TaskSampleMode mode, Eigen::Index capacity, std::uint64_t seed)
    : mode_(mode), capacity_(capacity), seed_(seed) {}

void TaskSample::start_segment() {
  rng_ = Rng(seed_, kSampleStream + static_cast<std::uint64_t>(segments_));
  ++segments_;
  kept_.resize(kept_.rows(), 0);
  seen_ = 0;
}

void TaskSample::offer(const Eigen::Ref<const Eigen::MatrixXf>& columns) {
  if (mode_ != TaskSampleMode::reservoir) return;
  if (kept_.cols() == 0) kept_.resize(columns.rows(), 0);
  if (columns.rows() != kept_.rows()) throw RunError("task sample: offered columns of another height");
  // The reservoir fills first, then column i (0-based) replaces a random slot with chance k/(i+1).
  const Eigen::Index fill = std::min<Eigen::Index>(capacity_ - kept_.cols(), columns.cols());
  if (fill > 0) {
    const Eigen::Index old = kept_.cols();
    kept_.conservativeResize(Eigen::NoChange, old + fill);
    kept_.rightCols(fill) = columns.leftCols(fill);
    seen_ += fill;
  }
  for (Eigen::Index c = std::max<Eigen::Index>(fill, 0); c < columns.cols(); ++c) {
    const std::uint64_t slot = rng_.below(static_cast<std::uint64_t>(seen_) + 1);
    if (slot < static_cast<std::uint64_t>(capacity_)) kept_.col(static_cast<Eigen::Index>(slot)) = columns.col(c);
    ++seen_;
  }
}

Eigen::MatrixXf TaskSample::columns(const Eigen::Ref<const Eigen::MatrixXf>& final_rollout) const {
  if (mode_ == TaskSampleMode::final_rollout) return final_rollout;
  return kept_;
}

std::vector<NamedVector> TaskSample::state(const std::string& name) const {
  if (mode_ != TaskSampleMode::reservoir || segments_ == 0) return {};
  std::vector<NamedVector> state{NamedVector::of_counts(name + "_sample_layout", {kept_.rows(), segments_, seen_})};
  // Between segments nothing is kept (and a NetCDF dimension cannot have length 0).
  if (kept_.size() > 0)
    state.push_back({name + "_sample", Eigen::Map<const Eigen::VectorXf>(kept_.data(), kept_.size())});
  return state;
}

void TaskSample::restore(const std::vector<NamedVector>& state, const std::string& name) {
  const bool present =
      std::any_of(state.begin(), state.end(), [&](const NamedVector& v) { return v.name == name + "_sample_layout"; });
  if (mode_ != TaskSampleMode::reservoir || !present) return;
  const std::vector<std::int64_t>& layout = state_counts(state, name + "_sample_layout");
  const auto rows = layout.size() == 3 ? static_cast<Eigen::Index>(layout[0]) : -1;
  const auto seen = layout.size() == 3 ? static_cast<long>(layout[2]) : -1;
  const Eigen::Index expected_columns = std::min<Eigen::Index>(capacity_, seen);
  const Eigen::VectorXf none;
  const Eigen::VectorXf& flat = expected_columns > 0 ? state_vector(state, name + "_sample") : none;
  if (rows < 0 || seen < 0 || flat.size() != rows * expected_columns) {
    throw InputError("checkpoint: the task sample '" + name + "' has the wrong size");
  }
  // The stream of the current segment, advanced past the draws its columns made.
  segments_ = static_cast<int>(layout[1]) - 1;
  start_segment();
  kept_ = Eigen::Map<const Eigen::MatrixXf>(flat.data(), rows, expected_columns);
  for (long i = capacity_; i < seen; ++i) rng_.below(static_cast<std::uint64_t>(i) + 1);
  seen_ = seen;
}

}  // namespace otec
