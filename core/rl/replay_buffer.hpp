#pragma once
// SAC's replay buffer: transitions (s, a, r, s′, terminal) in preallocated column storage, so
// storing a step and drawing a minibatch allocate nothing. How it meets a new task is its
// policy (sac.replay): `reset` empties it (Continual World's default), `keep` goes on as one
// FIFO ring over all tasks, `reservoir` keeps a uniform sample of every transition seen
// (Vitter's algorithm R, as Continual World's ReservoirReplayBuffer).
#include <Eigen/Dense>
#include <cstdint>
#include <string>

#include "core/common/rng.hpp"

namespace otec {

enum class ReplayPolicy { reset, keep, reservoir };
ReplayPolicy parse_replay_policy(const std::string& name);  // throws InputError naming sac.replay

// A minibatch of transitions, columns of the buffer's.
struct TransitionBatch {
  Eigen::MatrixXf observations, actions, next_observations;  // obs × B, act × B, obs × B
  Eigen::VectorXf rewards, terminals;                        // terminals: 1 where s′ is terminal
  TransitionBatch(int observation_size, int action_size, Eigen::Index batch);
};

class ReplayBuffer {
 public:
  ReplayBuffer(int observation_size, int action_size, Eigen::Index capacity, ReplayPolicy policy);

  // At a task's start: `reset` empties the buffer; the others keep it.
  void start_task();
  // The action as the env received it (tanh-squashed); `terminal` only for a true terminal
  // state (a time limit is not one). `rng` decides a full reservoir's replacement.
  void store(const float* observation, const float* action, float reward, const float* next_observation, bool terminal,
             Rng& rng);
  // `batch.observations.cols()` transitions drawn uniformly with replacement.
  void sample(Rng& rng, TransitionBatch& batch) const;

  Eigen::Index size() const { return size_; }
  int observation_size() const { return static_cast<int>(observations_.rows()); }
  int action_size() const { return static_cast<int>(actions_.rows()); }
  Eigen::Index capacity() const { return capacity_; }
  std::int64_t seen() const { return seen_; }  // transitions stored since the buffer began (reservoir's count)
  ReplayPolicy policy() const { return policy_; }

  // For checkpoints: the first size() columns are the contents; next_ is where a FIFO writes next.
  struct State {
    Eigen::MatrixXf observations, actions, next_observations;
    Eigen::VectorXf rewards, terminals;
    std::int64_t seen = 0, next = 0;
  };
  State state() const;
  void restore(const State& state);  // throws std::invalid_argument if it does not fit

 private:
  Eigen::Index capacity_;
  ReplayPolicy policy_;
  Eigen::MatrixXf observations_, actions_, next_observations_;
  Eigen::VectorXf rewards_, terminals_;
  Eigen::Index size_ = 0, next_ = 0;
  std::int64_t seen_ = 0;
};

}  // namespace otec
