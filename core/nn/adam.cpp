#include "core/nn/adam.hpp"

#include <cmath>

#include "core/nn/simd_kernels.hpp"

namespace otec {

Adam::Adam(AdamConfig config, Eigen::Index size, GemmPath path)
    : config_(config), m_(Eigen::VectorXf::Zero(size)), v_(Eigen::VectorXf::Zero(size)), path_(path) {}

// PyTorch's rule, each float in one pass of the kernels (core/nn/gemm_kernels.hpp, AdamStep):
// the bias corrections in double once per step, rounded to float; each moment β·m + (1 − β)·g
// as one fused multiply-add of g (the form GCC's contraction gave the expressions before they
// were written out, so the floats do not depend on the optimizer); exact √. One load and
// one store per vector and float: the step is bound by that traffic.
void Adam::step(Eigen::Ref<Eigen::VectorXf> params, const Eigen::Ref<const Eigen::VectorXf>& grads, float grad_scale) {
  ++t_;
  const double bias1 = 1.0 - std::pow(config_.beta1, static_cast<double>(t_));
  const double bias2 = 1.0 - std::pow(config_.beta2, static_cast<double>(t_));
  gemm::AdamStep a;
  a.g = grads.data();
  a.scale = grad_scale;
  a.scaled = grad_scale != 1.0F;
  a.m = m_.data(), a.v = v_.data(), a.params = params.data();
  a.size = grads.size();
  a.b1 = static_cast<float>(config_.beta1), a.keep1 = 1.0F - a.b1;
  a.b2 = static_cast<float>(config_.beta2), a.keep2 = 1.0F - a.b2;
  a.step_size = static_cast<float>(config_.learning_rate / bias1);
  a.root_bias2 = static_cast<float>(std::sqrt(bias2));
  a.eps = static_cast<float>(config_.eps);
  simd_kernels(path_).adam(a);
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
