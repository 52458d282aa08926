#include "core/cl/mas.hpp"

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

void Mas::end_task(const TaskEnd& task) {
  const Eigen::VectorXf omega = mas_importance(ppo_network(task.network, "MAS"), task.parameters,
                                               sample_.columns(task.final_rollout_states), config_.regularize_critic);
  consolidate(omega.head(regularized_count(task.network, config_.regularize_critic)), task.parameters, Combine::add);
  sample_.clear();
}

}  // namespace otec
