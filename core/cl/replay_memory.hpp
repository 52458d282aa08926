#pragma once
// What the replay methods (BC, A-GEM) keep of past tasks: columns of per-sample data, drawn
// in minibatches with replacement from a stream that restarts for every task (stream
// kMemoryStream + task), so a run resumed at a task boundary draws the same minibatches.
#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

#include "core/cl/regularizer.hpp"

namespace otec {

class ReplayMemory {
 public:
  explicit ReplayMemory(std::uint64_t seed) : seed_(seed) {}

  // Appends the last `count` columns of `columns` (all of them when there are fewer); the
  // first append fixes the number of rows.
  void append(const Eigen::Ref<const Eigen::MatrixXf>& columns, Eigen::Index count);
  // Restarts the minibatch stream for task `task` (0-based position in training order).
  void start_task(int task);
  // Fills the first `batch` columns of `out` with randomly drawn samples.
  void draw(Eigen::Index batch, Eigen::MatrixXf& out);

  const Eigen::MatrixXf& data() const { return data_; }
  Eigen::Index size() const { return data_.cols(); }
  bool empty() const { return data_.cols() == 0; }

  // The samples as one flat vector (column-major) under `name`, and back (`rows` per sample).
  NamedVector state(const std::string& name) const;
  void restore(const std::vector<NamedVector>& state, const std::string& name, Eigen::Index rows);

 private:
  std::uint64_t seed_;
  Eigen::MatrixXf data_;
  Rng rng_{0};
};

}  // namespace otec
