#include "core/rl/sac_agent.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/common/errors.hpp"
#include "core/rl/rng_streams.hpp"

namespace otec {

SacAgent::SacAgent(int observation_size, int action_size, const NetworkConfig& network, const SacConfig& sac,
                   std::uint64_t seed)
    : config_(sac),
      network_config_(network),
      network_(observation_size, network, action_size),
      params_(Eigen::VectorXf::Zero(network_.parameter_count())),
      target_(Eigen::VectorXf::Zero(2 * network_.critic_count())),
      grads_(Eigen::VectorXf::Zero(network_.parameter_count())),
      log_alpha_(Eigen::VectorXf::Constant(1, static_cast<float>(sac.initial_log_alpha))),
      log_alpha_grad_(Eigen::VectorXf::Zero(1)),
      actor_adam_({sac.learning_rate, 0.9, 0.999, sac.adam_eps}, network_.actor_count()),
      critic_adam_({sac.learning_rate, 0.9, 0.999, sac.adam_eps}, 2 * network_.critic_count()),
      alpha_adam_({sac.learning_rate, 0.9, 0.999, sac.adam_eps}, 1),
      action_rng_(seed, kActionStream),
      minibatch_rng_(seed, kMinibatchStream),
      noise_rng_(seed, kPolicyNoiseStream),
      method_rng_(seed, kFisherStream),
      replay_(observation_size, action_size, sac.buffer_size, parse_replay_policy(sac.replay)),
      loss_(network_, sac.batch_size),
      reference_loss_(network_, sac.batch_size),
      batch_(observation_size, action_size, sac.batch_size),
      noise_(action_size, sac.batch_size),
      next_noise_(action_size, sac.batch_size),
      step_ws_(network_.actor().shape(), 1),
      step_obs_(Eigen::MatrixXf::Zero(observation_size, 1)),
      block_observations_(Eigen::MatrixXf::Zero(observation_size, sac.update_every)) {
  Rng init_rng(seed, kInitStream);
  network_.initialize(params_.data(), init_rng);
  target_ = params_.tail(target_.size());
}

void SacAgent::start_task(Environment& env) {
  replay_.start_task();
  task_steps_ = 0;
  last_obs_ = env.reset();
}

void SacAgent::env_step(Environment& env) {
  const int dims = network_.action_size();
  step_obs_.col(0) = Eigen::Map<const Eigen::VectorXf>(last_obs_, step_obs_.rows());
  float action[kMaxActionSize];
  if (task_steps_ < config_.start_steps) {
    for (int d = 0; d < dims; ++d) action[d] = static_cast<float>(2.0 * action_rng_.uniform() - 1.0);
  } else {
    const auto out = network_.actor().forward(params_.data(), step_obs_, step_ws_);
    for (int d = 0; d < dims; ++d) {
      const float log_std =
          std::clamp(out(dims + d, 0), static_cast<float>(kSacLogStdMin), static_cast<float>(kSacLogStdMax));
      action[d] = std::tanh(out(d, 0) + std::exp(log_std) * static_cast<float>(action_rng_.normal()));
    }
  }
  const StepResult result = env.step(action);
  const auto reward = static_cast<float>(result.reward);
  if (!std::isfinite(reward)) throw NumericalError("non-finite reward at env step " + std::to_string(task_steps_ + 1));
  // A time limit is not a terminal state: the backup bootstraps through it.
  replay_.store(step_obs_.data(), action, reward, result.observation, result.terminated, action_rng_);
  last_obs_ = result.terminated || result.truncated ? env.reset() : result.observation;
}

void SacAgent::gradient_step(MethodHooks* hooks, SacUpdateStats& stats) {
  replay_.sample(minibatch_rng_, batch_);
  for (Eigen::Index i = 0; i < noise_.size(); ++i) noise_.data()[i] = static_cast<float>(noise_rng_.normal());
  for (Eigen::Index i = 0; i < next_noise_.size(); ++i) next_noise_.data()[i] = static_cast<float>(noise_rng_.normal());
  const SacMinibatch<float> minibatch{batch_.observations, batch_.actions, batch_.rewards, batch_.next_observations,
                                      batch_.terminals,    noise_,         next_noise_};
  const SacLossTerms terms =
      loss_.evaluate(params_.data(), target_.data(), log_alpha_[0], minibatch,
                     {config_.gamma, config_.target_entropy * network_.action_size()}, grads_.data());
  const bool observes_steps = hooks != nullptr && hooks->observes_steps();
  if (observes_steps) task_grads_ = grads_;
  if (hooks != nullptr) hooks->add_gradient(params_, grads_);
  const Eigen::Index actor = network_.actor_count(), critics = target_.size();
  const float actor_norm = grads_.head(actor).norm(), critic_norm = grads_.tail(critics).norm();
  if (!std::isfinite(terms.q_loss + terms.actor_loss) || !std::isfinite(actor_norm + critic_norm)) {
    throw NumericalError(std::string("non-finite ") +
                         (std::isfinite(terms.q_loss + terms.actor_loss) ? "gradient" : "loss") + " in the SAC update");
  }
  const auto max_norm = static_cast<float>(config_.max_grad_norm);
  const bool clip = max_norm > 0.0F;
  actor_adam_.step(params_.head(actor), grads_.head(actor), clip ? clip_scale(actor_norm, max_norm) : 1.0F);
  critic_adam_.step(params_.tail(critics), grads_.tail(critics), clip ? clip_scale(critic_norm, max_norm) : 1.0F);
  log_alpha_grad_[0] = static_cast<float>(terms.d_log_alpha);
  alpha_adam_.step(log_alpha_, log_alpha_grad_);
  if (hooks != nullptr) hooks->constrain(params_);
  if (observes_steps) hooks->after_step(task_grads_, params_);
  // target ← polyak·target + (1 − polyak)·critic, elementwise in float.
  const auto keep = static_cast<float>(config_.polyak), take = 1.0F - keep;
  target_ = keep * target_ + take * params_.tail(critics);
  ++stats.gradient_steps;
  stats.q_loss += terms.q_loss;
  stats.actor_loss += terms.actor_loss;
  stats.alpha_loss += terms.alpha_loss;
  stats.entropy += terms.entropy;
  stats.q_mean += terms.q_mean;
}

void SacAgent::gradient(const float* parameters, const TransitionBatch& batch, Eigen::VectorXf& out) {
  const Eigen::Index n = batch.observations.cols();
  if (n > noise_.cols()) throw std::invalid_argument("SAC: a remembered batch larger than sac.batch_size");
  for (Eigen::Index i = 0; i < network_.action_size() * n; ++i)
    noise_.data()[i] = static_cast<float>(noise_rng_.normal());
  for (Eigen::Index i = 0; i < network_.action_size() * n; ++i) {
    next_noise_.data()[i] = static_cast<float>(noise_rng_.normal());
  }
  const SacMinibatch<float> minibatch{batch.observations,      batch.actions,   batch.rewards,
                                      batch.next_observations, batch.terminals, noise_.leftCols(n),
                                      next_noise_.leftCols(n)};
  reference_loss_.evaluate(parameters, target_.data(), log_alpha_[0], minibatch,
                           {config_.gamma, config_.target_entropy * network_.action_size()}, out.data());
}

void SacAgent::train_task(Environment& env, long timesteps, MethodHooks* hooks,
                          const std::function<void(long)>& after_block, bool reset) {
  if (reset) start_task(env);
  const long every = config_.update_every;
  long done = 0;
  while (done < timesteps) {
    SacUpdateStats stats;
    const long block = std::min(every, timesteps - done);  // the task's last block may be short
    for (long k = 0; k < block; ++k) {
      env_step(env);
      block_observations_.col(k) = step_obs_.col(0);
      // Continual World's schedule: after the step at task step t, if t ≥ update_after and t is a
      // multiple of update_every, update_every gradient steps.
      if (task_steps_ >= config_.update_after && task_steps_ % every == 0) {
        for (long g = 0; g < every; ++g) gradient_step(hooks, stats);
      }
      ++task_steps_;
    }
    done += block;
    last_block_ = block;
    // A block before update_after has no gradient step: its losses are blank, not zero.
    const double n = stats.gradient_steps > 0 ? stats.gradient_steps : std::numeric_limits<double>::quiet_NaN();
    for (double* mean : {&stats.q_loss, &stats.actor_loss, &stats.alpha_loss, &stats.entropy, &stats.q_mean})
      *mean /= n;
    stats.alpha = std::exp(static_cast<double>(log_alpha_[0]));
    if (!params_.allFinite()) throw NumericalError("non-finite parameters after the SAC update");
    last_update_ = stats;
    if (after_block) after_block(done);
  }
}

std::vector<double> SacAgent::update_quantities(double penalty) const {
  const SacUpdateStats& s = last_update_;
  return {s.q_loss, s.actor_loss, s.alpha_loss, s.alpha, s.entropy, s.q_mean, penalty};
}

namespace {

Eigen::VectorXf flat(const Eigen::MatrixXf& m) { return Eigen::Map<const Eigen::VectorXf>(m.data(), m.size()); }

Eigen::MatrixXf columns(const Eigen::VectorXf& v, Eigen::Index rows) {
  if (rows <= 0 || v.size() % rows != 0) throw std::invalid_argument("a replay matrix of the wrong size");
  return Eigen::Map<const Eigen::MatrixXf>(v.data(), rows, v.size() / rows);
}

void restore_adam(Adam& adam, const LearnerState& state, const std::string& name) {
  const Eigen::VectorXf& m = state_vector(state, name + "_adam_m");
  const Eigen::VectorXf& v = state_vector(state, name + "_adam_v");
  if (m.size() != adam.first_moment().size() || v.size() != m.size()) {
    throw std::invalid_argument("the " + name + " optimizer's moments do not match the network");
  }
  adam.first_moment() = m;
  adam.second_moment() = v;
  adam.step_count() = state_integer(state, name + "_adam_step");
}

}  // namespace

LearnerState SacAgent::state() const {
  const ReplayBuffer::State replay = replay_.state();
  LearnerState s;
  s.vectors = {{"target_parameters", target_},
               {"log_alpha", log_alpha_},
               {"actor_adam_m", actor_adam_.first_moment()},
               {"actor_adam_v", actor_adam_.second_moment()},
               {"critic_adam_m", critic_adam_.first_moment()},
               {"critic_adam_v", critic_adam_.second_moment()},
               {"alpha_adam_m", alpha_adam_.first_moment()},
               {"alpha_adam_v", alpha_adam_.second_moment()},
               {"replay_observations", flat(replay.observations)},
               {"replay_actions", flat(replay.actions)},
               {"replay_next_observations", flat(replay.next_observations)},
               {"replay_rewards", replay.rewards},
               {"replay_terminals", replay.terminals}};
  s.integers = {{"actor_adam_step", actor_adam_.step_count()},
                {"critic_adam_step", critic_adam_.step_count()},
                {"alpha_adam_step", alpha_adam_.step_count()},
                {"replay_seen", replay.seen},
                {"replay_next", replay.next},
                {"task_steps", task_steps_}};
  s.generators = {{"action", action_rng_.state()},
                  {"minibatch", minibatch_rng_.state()},
                  {"noise", noise_rng_.state()},
                  {"fisher", method_rng_.state()}};
  return s;
}

void SacAgent::restore(const LearnerState& state) {
  const Eigen::VectorXf& target = state_vector(state, "target_parameters");
  const Eigen::VectorXf& log_alpha = state_vector(state, "log_alpha");
  if (target.size() != target_.size() || log_alpha.size() != 1) {
    throw std::invalid_argument("the target critics do not match the network");
  }
  restore_adam(actor_adam_, state, "actor");
  restore_adam(critic_adam_, state, "critic");
  restore_adam(alpha_adam_, state, "alpha");
  ReplayBuffer::State replay;
  const auto obs = static_cast<Eigen::Index>(network_.observation_size());
  replay.observations = columns(state_vector(state, "replay_observations"), obs);
  replay.actions = columns(state_vector(state, "replay_actions"), network_.action_size());
  replay.next_observations = columns(state_vector(state, "replay_next_observations"), obs);
  replay.rewards = state_vector(state, "replay_rewards");
  replay.terminals = state_vector(state, "replay_terminals");
  replay.seen = state_integer(state, "replay_seen");
  replay.next = state_integer(state, "replay_next");
  replay_.restore(replay);
  if (!action_rng_.set_state(state_generator(state, "action")) ||
      !minibatch_rng_.set_state(state_generator(state, "minibatch")) ||
      !noise_rng_.set_state(state_generator(state, "noise")) ||
      !method_rng_.set_state(state_generator(state, "fisher"))) {
    throw std::invalid_argument("damaged random-generator state");
  }
  target_ = target;
  log_alpha_ = log_alpha;
  task_steps_ = static_cast<long>(state_integer(state, "task_steps"));
}

Eigen::MatrixXf SacAgent::deterministic_actions(const Eigen::Ref<const Eigen::MatrixXf>& observations) const {
  return deterministic_actions(observations, params_);
}

Eigen::MatrixXf SacAgent::deterministic_actions(const Eigen::Ref<const Eigen::MatrixXf>& observations,
                                                const Eigen::VectorXf& parameters) const {
  MlpWorkspace<float>& ws = evaluation_ws_.at_least(network_.actor().shape(), observations.cols());
  const auto out = network_.actor().forward(parameters.data(), observations, ws);
  return out.topRows(network_.action_size()).array().tanh().matrix();
}

}  // namespace otec
