#include "core/rl/learner.hpp"

#include <stdexcept>

namespace otec {

const char* learner_name(LearnerKind kind) { return kind == LearnerKind::sac ? "sac" : "ppo"; }

std::vector<std::string> update_quantity_names(LearnerKind kind, std::size_t actions) {
  if (kind == LearnerKind::sac) return {"q_loss", "actor_loss", "alpha_loss", "alpha", "entropy", "q_mean", "penalty"};
  std::vector<std::string> names = {"policy_loss",   "value_loss",         "entropy",   "approx_kl",
                                    "clip_fraction", "explained_variance", "grad_norm", "penalty"};
  names.reserve(names.size() + actions);
  for (std::size_t d = 0; d < actions; ++d) names.push_back("log_std_" + std::to_string(d));
  return names;
}

LearnerStateNames learner_state_names(LearnerKind kind) {
  if (kind == LearnerKind::ppo) return {{"adam_m", "adam_v"}, {"adam_step"}, {"action", "minibatch", "fisher"}};
  return {{"target_parameters", "log_alpha", "actor_adam_m", "actor_adam_v", "critic_adam_m", "critic_adam_v",
           "alpha_adam_m", "alpha_adam_v", "replay_observations", "replay_actions", "replay_next_observations",
           "replay_rewards", "replay_terminals"},
          {"actor_adam_step", "critic_adam_step", "alpha_adam_step", "replay_seen", "replay_next", "task_steps"},
          {"action", "minibatch", "noise", "fisher"}};
}

namespace {

template <typename T>
const T& find(const std::vector<std::pair<std::string, T>>& entries, const std::string& name) {
  for (const auto& [key, value] : entries) {
    if (key == name) return value;
  }
  throw std::invalid_argument("no " + name + " in the learner's state");
}

}  // namespace

const Eigen::VectorXf& state_vector(const LearnerState& state, const std::string& name) {
  return find(state.vectors, name);
}
std::int64_t state_integer(const LearnerState& state, const std::string& name) { return find(state.integers, name); }
const std::string& state_generator(const LearnerState& state, const std::string& name) {
  return find(state.generators, name);
}

}  // namespace otec
