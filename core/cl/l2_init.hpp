#pragma once
// L2-init (Kumar et al. 2023, regenerative regularization): λ·Σ(θ − θ₀)² toward the initial
// parameters from the first task on. It never consolidates: it keeps the network plastic
// rather than protecting what a task learned.
#include "core/cl/quadratic_penalty.hpp"
#include "core/common/config_schema.hpp"

namespace otec {

// `l2_init`: λ·Σ(θ − θ₀)² toward the initial parameters, from the first task on.
struct L2InitConfig {
  double lambda = 0.001;           // strength λ
  bool regularize_critic = false;  // also pull the critic
};

inline void describe(ConfigVisitor& v, L2InitConfig& c) {
  v.field({"lambda", &c.lambda, "strength λ of ppo_l2_init when experiment.lambda is empty"});
  v.field({"regularize_critic", &c.regularize_critic, "also pull the critic toward its initial parameters"});
}

class L2Init final : public QuadraticPenalty {
 public:
  L2Init(double lambda, const L2InitConfig& config) : QuadraticPenalty(lambda), config_(config) {}
  void start_task(const TaskStart& task) override;
  void end_task(const TaskEnd& /*task*/) override {}

 private:
  L2InitConfig config_;
};

}  // namespace otec
