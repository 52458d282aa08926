#include "core/rl/ppo_agent.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/common/errors.hpp"
#include "core/rl/gaussian.hpp"

namespace otec {

static_assert(kMaxActionSize == static_cast<int>(kMaxActions), "a plant's controls fit the agent's arrays");

PpoAgent::PpoAgent(int observation_size, int action_size, const NetworkConfig& network, const PpoConfig& ppo,
                   std::uint64_t seed)
    : config_(ppo),
      network_config_(network),
      network_(observation_size, network, action_size),
      params_(Eigen::VectorXf::Zero(network_.parameter_count())),
      grads_(Eigen::VectorXf::Zero(network_.parameter_count())),
      task_grads_(Eigen::VectorXf::Zero(network_.parameter_count())),
      adam_({ppo.learning_rate, 0.9, 0.999, ppo.adam_eps}, network_.parameter_count()),
      action_rng_(seed, kActionStream),
      minibatch_rng_(seed, kMinibatchStream),
      fisher_rng_(seed, kFisherStream),
      buffer_(observation_size, action_size, ppo.n_steps),
      loss_(network_, ppo.batch_size),
      step_actor_ws_(network_.actor().shape(), 1),
      step_critic_ws_(network_.critic().shape(), 1),
      step_obs_(Eigen::MatrixXf::Zero(observation_size, 1)),
      mb_obs_(Eigen::MatrixXf::Zero(observation_size, ppo.batch_size)),
      mb_actions_(Eigen::MatrixXf::Zero(action_size, ppo.batch_size)),
      mb_log_probs_(Eigen::VectorXf::Zero(ppo.batch_size)),
      mb_advantages_(Eigen::VectorXf::Zero(ppo.batch_size)),
      mb_returns_(Eigen::VectorXf::Zero(ppo.batch_size)),
      order_(static_cast<std::size_t>(ppo.n_steps)) {
  Rng init_rng(seed, kInitStream);
  network_.initialize(params_.data(), network.log_std_init, init_rng);
}

void PpoAgent::start_task(Environment& env) {
  last_obs_ = env.reset();
  last_episode_start_ = true;
}

float PpoAgent::value_of(const float* observation) {
  step_obs_.col(0) = Eigen::Map<const Eigen::VectorXf>(observation, step_obs_.rows());
  return network_.critic().forward(params_.data() + network_.critic_offset(), step_obs_, step_critic_ws_)(0, 0);
}

void PpoAgent::collect_rollout(Environment& env) {
  const auto gamma = static_cast<float>(config_.gamma);
  const float* log_std = params_.data() + network_.log_std_offset();
  for (Eigen::Index step = 0; step < buffer_.size(); ++step) {
    step_obs_.col(0) = Eigen::Map<const Eigen::VectorXf>(last_obs_, step_obs_.rows());
    buffer_.observations.col(step) = step_obs_.col(0);
    const auto mean = network_.actor().forward(params_.data(), step_obs_, step_actor_ws_);
    const float value =
        network_.critic().forward(params_.data() + network_.critic_offset(), step_obs_, step_critic_ws_)(0, 0);
    const bool squash = network_.squashed();
    const int actions = network_.action_size();
    float action[kMaxActionSize], squashed[kMaxActionSize];
    for (int d = 0; d < actions; ++d) {
      action[d] = mean(d, 0) + std::exp(log_std[d]) * static_cast<float>(action_rng_.normal());
      buffer_.actions(d, step) = action[d];
      if (squash) squashed[d] = std::tanh(action[d]);
    }
    buffer_.log_probs[step] = squash ? squashed_gaussian_log_prob(action, mean.col(0).data(), log_std, actions)
                                     : gaussian_log_prob(action, mean.col(0).data(), log_std, actions);
    buffer_.values[step] = value;
    buffer_.episode_starts[step] = last_episode_start_ ? 1.0f : 0.0f;

    // The buffer keeps u; the env gets tanh(u), or u itself, which it clips.
    const StepResult result = env.step(squash ? squashed : action);
    float reward = static_cast<float>(result.reward);
    const bool done = result.terminated || result.truncated;
    if (result.truncated) {
      // A time limit is not a terminal state: bootstrap from V(s_T), as SB3 does.
      reward += gamma * value_of(result.observation);
    }
    if (!std::isfinite(reward)) throw NumericalError("non-finite reward in the rollout");
    buffer_.rewards[step] = reward;
    last_obs_ = done ? env.reset() : result.observation;
    last_episode_start_ = done;
  }
  compute_gae(buffer_, value_of(last_obs_), last_episode_start_, config_.gamma, config_.gae_lambda);
}

namespace {

// SB3's explained_variance(values, returns): 1 − Var(y − ŷ)/Var(y), population variances; NaN
// when the returns do not vary.
double explained_variance(const RolloutBuffer& buffer) {
  // Two passes in double, without temporaries (the update loop allocates nothing).
  const Eigen::Index n = buffer.returns.size();
  double mean_y = 0.0, mean_r = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    mean_y += buffer.returns[i];
    mean_r += static_cast<double>(buffer.returns[i]) - buffer.values[i];
  }
  mean_y /= static_cast<double>(n);
  mean_r /= static_cast<double>(n);
  double var_y = 0.0, var_r = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double y = buffer.returns[i], r = y - buffer.values[i];
    var_y += (y - mean_y) * (y - mean_y);
    var_r += (r - mean_r) * (r - mean_r);
  }
  return var_y == 0.0 ? std::numeric_limits<double>::quiet_NaN() : 1.0 - var_r / var_y;
}

}  // namespace

UpdateStats PpoAgent::update(MethodHooks* hooks) {
  const PpoCoefficients coefficients{config_.clip_range, config_.vf_coef, config_.ent_coef, true};
  const auto n = static_cast<std::size_t>(buffer_.size());
  const auto batch = static_cast<std::size_t>(config_.batch_size);
  const auto max_norm = static_cast<float>(config_.max_grad_norm);
  const bool observes_steps = hooks != nullptr && hooks->observes_steps();
  UpdateStats stats;
  for (int epoch = 0; epoch < config_.n_epochs; ++epoch) {
    minibatch_rng_.permutation(order_);
    for (std::size_t start = 0; start < n; start += batch) {
      const std::size_t size = std::min(batch, n - start);
      for (std::size_t k = 0; k < size; ++k) {
        const auto src = static_cast<Eigen::Index>(order_[start + k]);
        const auto dst = static_cast<Eigen::Index>(k);
        mb_obs_.col(dst) = buffer_.observations.col(src);
        mb_actions_.col(dst) = buffer_.actions.col(src);
        mb_log_probs_[dst] = buffer_.log_probs[src];
        mb_advantages_[dst] = buffer_.advantages[src];
        mb_returns_[dst] = buffer_.returns[src];
      }
      const auto b = static_cast<Eigen::Index>(size);
      const PpoMinibatch<float> minibatch{mb_obs_.leftCols(b), mb_actions_.leftCols(b), mb_log_probs_.head(b),
                                          mb_advantages_.head(b), mb_returns_.head(b)};
      stats.last = loss_.evaluate(params_.data(), minibatch, coefficients, grads_.data(), GradientWrite::overwrite);
      if (observes_steps) task_grads_ = grads_;
      if (hooks != nullptr) hooks->add_gradient(params_, grads_);
      stats.grad_norm = grads_.norm();
      stats.policy_loss += stats.last.policy_loss;
      stats.value_loss += stats.last.value_loss;
      stats.entropy -= stats.last.entropy_loss;
      stats.approx_kl += stats.last.approx_kl;
      stats.clip_fraction += stats.last.clip_fraction;
      stats.grad_norm_mean += stats.grad_norm;
      // A NaN anywhere in the gradient makes the norm NaN; one check covers loss, penalty and grads.
      if (!std::isfinite(stats.last.total) || !std::isfinite(stats.grad_norm)) {
        throw NumericalError(std::string("non-finite ") + (std::isfinite(stats.last.total) ? "gradient" : "loss") +
                             " in the PPO update");
      }
      adam_.step(params_, grads_, clip_scale(stats.grad_norm, max_norm));  // clip_grad_norm_ then Adam
      if (hooks != nullptr) hooks->constrain(params_);
      if (observes_steps) hooks->after_step(task_grads_, params_);
      ++stats.minibatches;
    }
  }
  if (!params_.allFinite()) throw NumericalError("non-finite parameters after the PPO update");
  const double count = std::max(stats.minibatches, 1);
  for (double* mean : {&stats.policy_loss, &stats.value_loss, &stats.entropy, &stats.approx_kl, &stats.clip_fraction,
                       &stats.grad_norm_mean}) {
    *mean /= count;
  }
  stats.explained_variance = explained_variance(buffer_);
  for (int d = 0; d < network_.action_size(); ++d)
    stats.log_std[static_cast<std::size_t>(d)] = params_[network_.log_std_offset() + d];
  last_update_ = stats;
  return stats;
}

void PpoAgent::train_task(Environment& env, long timesteps, MethodHooks* hooks,
                          const std::function<void(long)>& after_rollout, bool reset) {
  if (reset) start_task(env);
  long done = 0;
  while (done < timesteps) {
    collect_rollout(env);
    done += buffer_.size();
    update(hooks);
    if (after_rollout) after_rollout(done);
  }
}

std::vector<double> PpoAgent::update_quantities(double penalty) const {
  const UpdateStats& s = last_update_;
  std::vector<double> values = {s.policy_loss,   s.value_loss,         s.entropy,        s.approx_kl,
                                s.clip_fraction, s.explained_variance, s.grad_norm_mean, penalty};
  const int actions = network_.action_size();
  values.reserve(values.size() + static_cast<std::size_t>(actions));
  for (int d = 0; d < actions; ++d) values.push_back(s.log_std[static_cast<std::size_t>(d)]);
  return values;
}

LearnerState PpoAgent::state() const {
  return {{{"adam_m", adam_.first_moment()}, {"adam_v", adam_.second_moment()}},
          {{"adam_step", adam_.step_count()}},
          {{"action", action_rng_.state()}, {"minibatch", minibatch_rng_.state()}, {"fisher", fisher_rng_.state()}}};
}

void PpoAgent::restore(const LearnerState& state) {
  const Eigen::VectorXf& m = state_vector(state, "adam_m");
  const Eigen::VectorXf& v = state_vector(state, "adam_v");
  if (m.size() != params_.size() || v.size() != params_.size()) {
    throw std::invalid_argument("Adam's moments do not match the network");
  }
  adam_.first_moment() = m;
  adam_.second_moment() = v;
  adam_.step_count() = state_integer(state, "adam_step");
  if (!action_rng_.set_state(state_generator(state, "action")) ||
      !minibatch_rng_.set_state(state_generator(state, "minibatch")) ||
      !fisher_rng_.set_state(state_generator(state, "fisher"))) {
    throw std::invalid_argument("damaged random-generator state");
  }
}

Eigen::MatrixXf PpoAgent::deterministic_actions(const Eigen::Ref<const Eigen::MatrixXf>& observations) const {
  return deterministic_actions(observations, params_);
}

Eigen::MatrixXf PpoAgent::deterministic_actions(const Eigen::Ref<const Eigen::MatrixXf>& observations,
                                                const Eigen::VectorXf& parameters) const {
  MlpWorkspace<float>& ws = evaluation_ws_.at_least(network_.actor().shape(), observations.cols());
  Eigen::MatrixXf actions = network_.actor().forward(parameters.data(), observations, ws);
  if (network_.squashed()) actions = actions.array().tanh().matrix();
  return actions;
}

}  // namespace otec
