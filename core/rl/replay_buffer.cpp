#include "core/rl/replay_buffer.hpp"

#include <stdexcept>

#include "core/common/errors.hpp"

namespace otec {

ReplayPolicy parse_replay_policy(const std::string& name) {
  if (name == "reset") return ReplayPolicy::reset;
  if (name == "keep") return ReplayPolicy::keep;
  if (name == "reservoir") return ReplayPolicy::reservoir;
  throw InputError("sac.replay: '" + name + "' is not reset, keep or reservoir");
}

TransitionBatch::TransitionBatch(int observation_size, int action_size, Eigen::Index batch)
    : observations(observation_size, batch),
      actions(action_size, batch),
      next_observations(observation_size, batch),
      rewards(batch),
      terminals(batch) {}

// The columns are left uninitialized: a large capacity costs memory only as it fills.
ReplayBuffer::ReplayBuffer(int observation_size, int action_size, Eigen::Index capacity, ReplayPolicy policy)
    : capacity_(capacity),
      policy_(policy),
      observations_(observation_size, capacity),
      actions_(action_size, capacity),
      next_observations_(observation_size, capacity),
      rewards_(capacity),
      terminals_(capacity) {}

void ReplayBuffer::start_task() {
  if (policy_ != ReplayPolicy::reset) return;
  size_ = 0;
  next_ = 0;
}

void ReplayBuffer::store(const float* observation, const float* action, float reward, const float* next_observation,
                         bool terminal, Rng& rng) {
  ++seen_;
  Eigen::Index slot = 0;
  if (size_ < capacity_) {
    slot = size_++;
    next_ = size_ % capacity_;
  } else if (policy_ == ReplayPolicy::reservoir) {
    // Algorithm R: the t-th transition replaces a uniform slot with probability capacity/t.
    const auto j = static_cast<std::int64_t>(rng.below(static_cast<std::uint64_t>(seen_)));
    if (j >= capacity_) return;
    slot = static_cast<Eigen::Index>(j);
  } else {
    slot = next_;
    next_ = (next_ + 1) % capacity_;
  }
  observations_.col(slot) = Eigen::Map<const Eigen::VectorXf>(observation, observations_.rows());
  actions_.col(slot) = Eigen::Map<const Eigen::VectorXf>(action, actions_.rows());
  next_observations_.col(slot) = Eigen::Map<const Eigen::VectorXf>(next_observation, next_observations_.rows());
  rewards_[slot] = reward;
  terminals_[slot] = terminal ? 1.0F : 0.0F;
}

void ReplayBuffer::sample(Rng& rng, TransitionBatch& batch) const {
  for (Eigen::Index k = 0; k < batch.observations.cols(); ++k) {
    const auto i = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(size_)));
    batch.observations.col(k) = observations_.col(i);
    batch.actions.col(k) = actions_.col(i);
    batch.next_observations.col(k) = next_observations_.col(i);
    batch.rewards[k] = rewards_[i];
    batch.terminals[k] = terminals_[i];
  }
}

ReplayBuffer::State ReplayBuffer::state() const {
  return {observations_.leftCols(size_),
          actions_.leftCols(size_),
          next_observations_.leftCols(size_),
          rewards_.head(size_),
          terminals_.head(size_),
          seen_,
          static_cast<std::int64_t>(next_)};
}

void ReplayBuffer::restore(const State& state) {
  const Eigen::Index n = state.observations.cols();
  if (n > capacity_ || state.observations.rows() != observations_.rows() || state.actions.rows() != actions_.rows() ||
      state.actions.cols() != n || state.next_observations.rows() != next_observations_.rows() ||
      state.next_observations.cols() != n || state.rewards.size() != n || state.terminals.size() != n ||
      state.next < 0 || state.next >= capacity_ || state.seen < n) {
    throw std::invalid_argument("the replay buffer's state does not fit its shape");
  }
  observations_.leftCols(n) = state.observations;
  actions_.leftCols(n) = state.actions;
  next_observations_.leftCols(n) = state.next_observations;
  rewards_.head(n) = state.rewards;
  terminals_.head(n) = state.terminals;
  size_ = n;
  next_ = static_cast<Eigen::Index>(state.next);
  seen_ = state.seen;
}

}  // namespace otec
