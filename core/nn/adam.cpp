#include "core/nn/adam.hpp"

#include <cmath>

namespace otec {

Adam::Adam(AdamConfig config, Eigen::Index size)
    : config_(config), m_(Eigen::VectorXf::Zero(size)), v_(Eigen::VectorXf::Zero(size)) {}

void Adam::step(Eigen::Ref<Eigen::VectorXf> params, const Eigen::Ref<const Eigen::VectorXf>& grads) {
  ++t_;
  const auto b1 = static_cast<float>(config_.beta1), b2 = static_cast<float>(config_.beta2);
  m_ = b1 * m_ + (1.0f - b1) * grads;
  v_ = b2 * v_ + (1.0f - b2) * grads.cwiseAbs2();
  const double bias1 = 1.0 - std::pow(config_.beta1, static_cast<double>(t_));
  const double bias2 = 1.0 - std::pow(config_.beta2, static_cast<double>(t_));
  const auto step_size = static_cast<float>(config_.learning_rate / bias1);
  const auto root_bias2 = static_cast<float>(std::sqrt(bias2));
  const auto eps = static_cast<float>(config_.eps);
  params.array() -= step_size * m_.array() / (v_.array().sqrt() / root_bias2 + eps);
}

float clip_grad_norm(Eigen::Ref<Eigen::VectorXf> grads, float max_norm) {
  const float norm = grads.norm();
  const float coef = max_norm / (norm + 1e-6f);
  if (coef < 1.0f) grads *= coef;
  return norm;
}

}  // namespace otec
