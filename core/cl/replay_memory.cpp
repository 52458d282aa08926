#include "core/cl/replay_memory.hpp"

#include <algorithm>

#include "core/cl/quadratic_penalty.hpp"
#include "core/common/errors.hpp"
#include "core/rl/ppo_agent.hpp"

namespace otec {

void ReplayMemory::append(const Eigen::Ref<const Eigen::MatrixXf>& columns, Eigen::Index count) {
  const Eigen::Index take = std::min(count, columns.cols());
  if (data_.cols() == 0) data_.resize(columns.rows(), 0);
  Eigen::MatrixXf grown(columns.rows(), data_.cols() + take);
  grown << data_, columns.rightCols(take);
  data_ = std::move(grown);
  ++tasks_;
}

void ReplayMemory::start_task() {
  rng_ = Rng(seed_, kMemoryStream + static_cast<std::uint64_t>(tasks_));
  draws_ = 0;
}

void ReplayMemory::draw(Eigen::Index batch, Eigen::MatrixXf& out) {
  const auto n = static_cast<std::uint64_t>(data_.cols());
  for (Eigen::Index b = 0; b < batch; ++b) out.col(b) = data_.col(static_cast<Eigen::Index>(rng_.below(n)));
  draws_ += batch;
}

std::vector<NamedVector> ReplayMemory::state(const std::string& name) const {
  if (empty()) return {};
  return {{name + "_memory", Eigen::Map<const Eigen::VectorXf>(data_.data(), data_.size())},
          NamedVector::of_counts(name + "_layout", {data_.rows(), tasks_, draws_})};
}

void ReplayMemory::restore(const std::vector<NamedVector>& state, const std::string& name) {
  const bool present =
      std::any_of(state.begin(), state.end(), [&](const NamedVector& v) { return v.name == name + "_layout"; });
  if (!present) return;
  const std::vector<std::int64_t>& layout = state_counts(state, name + "_layout");
  const Eigen::VectorXf& flat = state_vector(state, name + "_memory");
  const auto rows = layout.size() == 3 ? static_cast<Eigen::Index>(layout[0]) : 0;
  if (rows <= 0 || flat.size() % rows != 0) throw InputError("checkpoint: memory '" + name + "' has the wrong size");
  data_ = Eigen::Map<const Eigen::MatrixXf>(flat.data(), rows, flat.size() / rows);
  tasks_ = static_cast<int>(layout[1]);
  // The stream of the current segment, advanced past the draws already made.
  start_task();
  const auto draws = static_cast<long>(layout[2]);
  const auto n = static_cast<std::uint64_t>(data_.cols());
  for (long d = 0; d < draws; ++d) rng_.below(n);
  draws_ = draws;
}

}  // namespace otec
