#pragma once
// What EWC, online EWC and MAS estimate importance on, and what BC and A-GEM remember: with
// `cl.task_sample: reservoir` a uniform sample of every rollout since the segment started (the
// task, or the stretch since the last consolidation), kept by reservoir sampling (Vitter's
// Algorithm R, one draw per column past the capacity); with `final_rollout` (the paper's EWC,
// Algorithm 1 line 16) the last rollout alone. The observations do not depend on the actions and
// a task's split is chronological, so the last rollout is always the same stretch of the year;
// the reservoir sees the whole task.
#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

#include "core/common/rng.hpp"
#include "core/rl/method_hooks.hpp"

namespace otec {

enum class TaskSampleMode { reservoir, final_rollout };
TaskSampleMode parse_task_sample_mode(const std::string& name);

// SAC's task sample: `count` transitions drawn uniformly with replacement from its replay
// buffer at the task's end, as Continual World's methods take theirs (sac.replay `reset`: the
// task's transitions; `keep` and `reservoir`: those of every task so far). Empty if the buffer is.
TransitionBatch replay_sample(const ReplayBuffer& replay, Eigen::Index count, Rng& rng);

class TaskSample {
 public:
  // The final_rollout mode.
  TaskSample() = default;
  // `capacity` columns at most; segment s draws from stream kSampleStream + s of `seed`.
  TaskSample(TaskSampleMode mode, Eigen::Index capacity, std::uint64_t seed);

  // A new segment: nothing kept, the next stream.
  void start_segment();
  // Offers a rollout's columns (the reservoir mode only keeps anything).
  void offer(const Eigen::Ref<const Eigen::MatrixXf>& columns);
  // The segment's sample: the reservoir's columns (in slot order), or `final_rollout` itself.
  Eigen::MatrixXf columns(const Eigen::Ref<const Eigen::MatrixXf>& final_rollout) const;
  // Drops the kept columns once the segment's consolidation used them (checkpoints stay small).
  void clear() {
    kept_.resize(kept_.rows(), 0);
    seen_ = 0;
  }

  TaskSampleMode mode() const { return mode_; }
  Eigen::Index capacity() const { return capacity_; }
  long seen() const { return seen_; }

  // For checkpoints: the counts <name>_sample_layout = [rows, segments started, columns seen] and, while a
  // segment keeps columns, <name>_sample (them, column-major); restore() puts the stream back where it stood by
  // replaying its draws. Nothing in the final_rollout mode or before the first segment.
  std::vector<NamedVector> state(const std::string& name) const;
  void restore(const std::vector<NamedVector>& state, const std::string& name);

 private:
  TaskSampleMode mode_ = TaskSampleMode::final_rollout;
  Eigen::Index capacity_ = 0;
  std::uint64_t seed_ = 0;
  Eigen::MatrixXf kept_;  // rows × min(capacity, seen)
  long seen_ = 0;
  int segments_ = 0;
  Rng rng_{0};
};

}  // namespace otec
