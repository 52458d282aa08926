#pragma once
// A base learning algorithm as the protocols drive it: PPO (ppo_agent.hpp) or SAC
// (sac_agent.hpp). The protocols train it task by task through an Environment, evaluate its
// deterministic policy, checkpoint and restore its state, and log its updates; they know
// nothing else of it. A continual-learning method hooks into its update through the
// MethodHooks it is given.
#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/common/rng.hpp"
#include "core/env/environment.hpp"
#include "core/rl/method_hooks.hpp"
#include "core/rl/policy_view.hpp"
#include "core/rl/ppo_config.hpp"
#include "core/rl/rollout_buffer.hpp"

namespace otec {

enum class LearnerKind { ppo, sac };
const char* learner_name(LearnerKind kind);  // "ppo", "sac"

// The diagnostics one update logs (train_stats.csv), by name, in the learner's order: PPO's
// policy_loss … log_std_k, SAC's q_loss … q_mean; both include `penalty`, the method's term.
std::vector<std::string> update_quantity_names(LearnerKind kind, std::size_t actions);

// Where the current environment's episode stands: what training continues from. The
// multitask reference keeps one per environment and switches between them.
struct EnvCursor {
  const float* observation = nullptr;
  bool episode_start = true;
};

// A learner's state beyond its parameters, for checkpoints: named float vectors (optimizer
// moments, target networks, the replay buffer's columns), named integers (step counts) and the
// random generators' states.
struct LearnerState {
  std::vector<std::pair<std::string, Eigen::VectorXf>> vectors;
  std::vector<std::pair<std::string, std::int64_t>> integers;
  std::vector<std::pair<std::string, std::string>> generators;
};

class Learner {
 public:
  virtual ~Learner() = default;
  virtual LearnerKind kind() const = 0;
  virtual int observation_size() const = 0;
  virtual int action_size() const = 0;
  virtual const NetworkConfig& network_config() const = 0;
  // What a continual-learning method sees of the networks, and the random stream its
  // consolidation draws from (EWC's sampled actions), kept in the learner's state.
  virtual const PolicyView& policy_view() const = 0;
  virtual Rng& method_rng() = 0;
  // PPO's last rollout, which the methods that sample a task take their columns from; null for a
  // learner without rollouts (SAC).
  virtual const RolloutBuffer* last_rollout() const { return nullptr; }
  // SAC's loss on remembered transitions (A-GEM's reference); null for PPO.
  virtual TransitionLoss* transition_loss() { return nullptr; }
  // SAC's replay buffer, which its methods draw a task's transitions from; null for PPO.
  virtual const ReplayBuffer* replay_buffer() const { return nullptr; }
  // The observations of the last update's env steps, in order (what a change detector watches).
  virtual Eigen::Ref<const Eigen::MatrixXf> last_observations() const = 0;
  // The flat vector the methods regularize and the evaluations act with.
  virtual Eigen::VectorXf& parameters() = 0;
  virtual const Eigen::VectorXf& parameters() const = 0;
  // A new task in `env` (SB3 resets at every learn(); SAC's replay buffer meets the task).
  virtual void start_task(Environment& env) = 0;
  // Trains until at least `timesteps` env steps of the task, one update at a time (a PPO rollout,
  // a SAC block of update_every steps), calling `after_update` with the task's steps so far.
  // `reset`: start_task first (else training continues where the cursor stands).
  virtual void train_task(Environment& env, long timesteps, MethodHooks* hooks,
                          const std::function<void(long)>& after_update, bool reset = true) = 0;
  // Env steps between two updates: the unit of train_task's progress.
  virtual long update_steps() const = 0;
  // The last update's diagnostics, by update_quantity_names(kind(), actions), with the method's
  // `penalty` after it.
  virtual std::vector<double> update_quantities(double penalty) const = 0;

  // The deterministic policy's actions (act × n) for observations (obs × n), with the learner's
  // parameters or others of the same layout (a task-aware method's per-task parameters).
  virtual Eigen::MatrixXf deterministic_actions(const Eigen::Ref<const Eigen::MatrixXf>& observations) const = 0;
  virtual Eigen::MatrixXf deterministic_actions(const Eigen::Ref<const Eigen::MatrixXf>& observations,
                                                const Eigen::VectorXf& parameters) const = 0;

  virtual EnvCursor cursor() const = 0;
  virtual void set_cursor(const EnvCursor& cursor) = 0;

  // Everything a resumed run needs beyond parameters(); restore() throws std::invalid_argument
  // naming what does not fit.
  virtual LearnerState state() const = 0;
  virtual void restore(const LearnerState& state) = 0;

 protected:
  Learner() = default;
  Learner(const Learner&) = default;
  Learner& operator=(const Learner&) = default;
};

// The names of a learner's state() entries, for readers of checkpoints.
struct LearnerStateNames {
  std::vector<std::string> vectors, integers, generators;
};
LearnerStateNames learner_state_names(LearnerKind kind);

// The entry of `state` named `name`; throws std::invalid_argument when it is missing.
const Eigen::VectorXf& state_vector(const LearnerState& state, const std::string& name);
std::int64_t state_integer(const LearnerState& state, const std::string& name);
const std::string& state_generator(const LearnerState& state, const std::string& name);

}  // namespace otec
