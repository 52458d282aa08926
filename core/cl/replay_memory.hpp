#pragma once
// What the replay methods (BC, A-GEM) keep of past tasks: columns of per-sample data, drawn
// in minibatches with replacement from a stream that restarts for every task (stream
// kMemoryStream + task), so a run resumed at a task boundary draws the same minibatches.
#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

#include "core/rl/method_hooks.hpp"

namespace otec {

class ReplayMemory {
 public:
  explicit ReplayMemory(std::uint64_t seed) : seed_(seed) {}

  // Appends a task's samples: the last `count` columns of `columns` (all of them when there are
  // fewer); the first task fixes the number of rows.
  void append(const Eigen::Ref<const Eigen::MatrixXf>& columns, Eigen::Index count);
  // Restarts the minibatch stream for the next task (the stream of its position in training
  // order, which is the number of tasks remembered).
  void start_task();
  // Fills the first `batch` columns of `out` with randomly drawn samples.
  void draw(Eigen::Index batch, Eigen::MatrixXf& out);

  const Eigen::MatrixXf& data() const { return data_; }
  Eigen::Index size() const { return data_.cols(); }
  bool empty() const { return data_.cols() == 0; }

  int tasks() const { return tasks_; }

  // For checkpoints: <name>_memory, the samples as one flat vector (column-major), and
  // the counts <name>_layout = [rows, tasks, draws since start_task]; none while empty. restore() puts
  // the minibatch stream back where it stood (a run resumed between consolidations).
  std::vector<NamedVector> state(const std::string& name) const;
  void restore(const std::vector<NamedVector>& state, const std::string& name);

 private:
  std::uint64_t seed_;
  Eigen::MatrixXf data_;
  int tasks_ = 0;
  long draws_ = 0;  // samples drawn since start_task
  Rng rng_{0};
};

}  // namespace otec
