#pragma once
// Adam over a flat parameter vector, with PyTorch's update rule (bias-corrected step size,
// eps added to the bias-corrected root of the second moment), and global-norm gradient
// clipping as torch.nn.utils.clip_grad_norm_.
#include <Eigen/Dense>
#include <cstdint>

#include "core/nn/gemm.hpp"

namespace otec {

struct AdamConfig {
  double learning_rate = 3e-4;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double eps = 1e-5;  // SB3's PPO passes eps=1e-5 to Adam
};

class Adam {
 public:
  // `path`: the kernel set that runs the step (every set gives the same floats).
  Adam(AdamConfig config, Eigen::Index size, GemmPath path = GemmPath::automatic);
  // One step on grads · grad_scale (the clipping factor, applied here so the gradient is
  // read once): moments, bias correction and parameters in one pass over the vectors.
  void step(Eigen::Ref<Eigen::VectorXf> params, const Eigen::Ref<const Eigen::VectorXf>& grads,
            float grad_scale = 1.0F);

  // State, for checkpoints.
  Eigen::VectorXf& first_moment() { return m_; }
  Eigen::VectorXf& second_moment() { return v_; }
  std::int64_t& step_count() { return t_; }
  const Eigen::VectorXf& first_moment() const { return m_; }
  const Eigen::VectorXf& second_moment() const { return v_; }
  std::int64_t step_count() const { return t_; }

 private:
  AdamConfig config_;
  Eigen::VectorXf m_, v_;
  GemmPath path_;
  std::int64_t t_ = 0;
};

// The factor torch.nn.utils.clip_grad_norm_ scales gradients of global L2 norm `norm` by so
// that it is at most max_norm: max_norm / (norm + 1e-6), or 1 when that is not below 1.
float clip_scale(float norm, float max_norm);

// Scales `grads` so their global L2 norm is at most max_norm; returns the norm before.
float clip_grad_norm(Eigen::Ref<Eigen::VectorXf> grads, float max_norm);

}  // namespace otec
