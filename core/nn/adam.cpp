#include "core/nn/adam.hpp"

#include <algorithm>
#include <cmath>

namespace otec {

namespace {
// Floats per block: the block's gradient, moments and parameters (16 KiB each) stay in L1
// between the moment updates and the parameter update. A multiple of the packet size, so
// every block but the last is whole packets, as the unblocked expressions were.
constexpr Eigen::Index kBlock = 4096;
}  // namespace

Adam::Adam(AdamConfig config, Eigen::Index size)
    : config_(config),
      m_(Eigen::VectorXf::Zero(size)),
      v_(Eigen::VectorXf::Zero(size)),
      scaled_(Eigen::VectorXf::Zero(std::min(size, kBlock))) {}

void Adam::step(Eigen::Ref<Eigen::VectorXf> params, const Eigen::Ref<const Eigen::VectorXf>& grads, float grad_scale) {
  ++t_;
  const auto b1 = static_cast<float>(config_.beta1), b2 = static_cast<float>(config_.beta2);
  const double bias1 = 1.0 - std::pow(config_.beta1, static_cast<double>(t_));
  const double bias2 = 1.0 - std::pow(config_.beta2, static_cast<double>(t_));
  const auto step_size = static_cast<float>(config_.learning_rate / bias1);
  const auto root_bias2 = static_cast<float>(std::sqrt(bias2));
  const auto eps = static_cast<float>(config_.eps);
  const auto update = [&](Eigen::Index start, const Eigen::Ref<const Eigen::VectorXf>& g) {
    auto m = m_.segment(start, g.size());
    auto v = v_.segment(start, g.size());
    m = b1 * m + (1.0F - b1) * g;
    v = b2 * v + (1.0F - b2) * g.cwiseAbs2();
    params.segment(start, g.size()).array() -= step_size * m.array() / (v.array().sqrt() / root_bias2 + eps);
  };
  for (Eigen::Index start = 0; start < grads.size(); start += kBlock) {
    const Eigen::Index size = std::min(kBlock, grads.size() - start);
    if (grad_scale == 1.0F) {
      update(start, grads.segment(start, size));
    } else {
      // Rounded to float first, exactly as clipping the whole gradient in place would.
      scaled_.head(size) = grads.segment(start, size) * grad_scale;
      update(start, scaled_.head(size));
    }
  }
}

float clip_scale(float norm, float max_norm) {
  const float coef = max_norm / (norm + 1e-6f);
  return coef < 1.0f ? coef : 1.0f;
}

float clip_grad_norm(Eigen::Ref<Eigen::VectorXf> grads, float max_norm) {
  const float norm = grads.norm();
  const float scale = clip_scale(norm, max_norm);
  if (scale < 1.0f) grads *= scale;
  return norm;
}

}  // namespace otec
