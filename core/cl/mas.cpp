#include "core/cl/mas.hpp"

#include "core/common/errors.hpp"

namespace otec {

Eigen::VectorXf mas_importance(const ActorCritic<float>& network, const Eigen::VectorXf& parameters,
                               const Eigen::MatrixXf& states, bool include_critic) {
  const Eigen::Index n = states.cols();
  Eigen::VectorXf importance = Eigen::VectorXf::Zero(parameters.size());
  if (n == 0) return importance;
  const float* params = parameters.data();
  MlpWorkspace<float> actor_ws(network.actor().shape(), n);
  const Eigen::MatrixXf mean = network.actor().forward(params, states, actor_ws);
  // ∂‖μ‖²/∂μ = 2μ per sample; the absolute per-sample gradients summed in one pass.
  network.actor().backward_absolute(params, states, 2.0F * mean, actor_ws, importance.data());
  // ‖log σ‖² does not depend on the state: |2 log σ| for every sample.
  const Eigen::Index ls = network.log_std_offset();
  const Eigen::Index actions = network.action_size();
  importance.segment(ls, actions) = static_cast<float>(n) * (2.0F * parameters.segment(ls, actions)).cwiseAbs();
  if (include_critic) {
    const float* critic = params + network.critic_offset();
    MlpWorkspace<float> critic_ws(network.critic().shape(), n);
    const Eigen::MatrixXf value = network.critic().forward(critic, states, critic_ws);
    network.critic().backward_absolute(critic, states, 2.0F * value, critic_ws,
                                       importance.data() + network.critic_offset());
  }
  importance /= static_cast<float>(n);
  return importance;
}

Eigen::VectorXf mas_importance(const SacNetwork<float>& network, const Eigen::VectorXf& parameters,
                               const TransitionBatch& sample, bool include_critic) {
  const Eigen::Index n = sample.observations.cols();
  Eigen::VectorXf importance = Eigen::VectorXf::Zero(parameters.size());
  if (n == 0) return importance;
  const float* params = parameters.data();
  MlpWorkspace<float> actor_ws(network.actor().shape(), n);
  const SacGaussian g = sac_gaussian(network, params, sample.observations, actor_ws);
  // ∂(‖μ‖² + ‖log σ‖²)/∂(μ, log σ) = (2μ, 2 log σ), nothing through log σ's clip.
  const int actions = network.action_size();
  Eigen::MatrixXf d_out(2 * actions, n);
  d_out.topRows(actions) = 2.0F * g.mean;
  d_out.bottomRows(actions) = 2.0F * g.log_std.cwiseProduct(g.inside);
  network.actor().backward_absolute(params, sample.observations, d_out, actor_ws, importance.data());
  if (include_critic) {
    const Eigen::MatrixXf inputs = critic_inputs(sample.observations, sample.actions);
    MlpWorkspace<float> critic_ws(network.critic().shape(), n);
    for (int k = 0; k < 2; ++k) {
      const float* critic = params + network.critic_offset(k);
      const Eigen::MatrixXf q = network.critic().forward(critic, inputs, critic_ws);
      network.critic().backward_absolute(critic, inputs, 2.0F * q, critic_ws,
                                         importance.data() + network.critic_offset(k));
    }
  }
  importance /= static_cast<float>(n);
  return importance;
}

Eigen::VectorXf Mas::task_importance(const ActorCritic<float>& network, const TaskEnd& task) const {
  return mas_importance(network, task.parameters, sample_.columns(task.final_rollout_states),
                        config_.regularize_critic);
}

Eigen::VectorXf Mas::task_importance(const SacNetwork<float>& network, const TaskEnd& task) const {
  if (task.replay == nullptr) throw RunError("MAS on SAC: the task ended without a replay buffer");
  return mas_importance(network, task.parameters, replay_sample(*task.replay, sample_.capacity(), task.rng),
                        config_.regularize_critic);
}

void Mas::end_task(const TaskEnd& task) {
  const Eigen::VectorXf omega =
      visit_network(task.network, [&](const auto& network) { return task_importance(network, task); });
  consolidate(omega.head(regularized_count(task.network, config_.regularize_critic)), task.parameters, Combine::add);
  sample_.clear();
}

}  // namespace otec
