#pragma once
// L2-init (Kumar et al. 2023, regenerative regularization): λ·Σ(θ − θ₀)² toward the initial
// parameters from the first task on. It never consolidates: it keeps the network plastic
// rather than protecting what a task learned.
#include "core/cl/method_configs.hpp"
#include "core/cl/quadratic_penalty.hpp"

namespace otec {

class L2Init final : public QuadraticPenalty {
 public:
  L2Init(double lambda, const L2InitConfig& config) : QuadraticPenalty(lambda), config_(config) {}
  void start_task(const TaskStart& task) override;
  void end_task(const TaskEnd& /*task*/) override {}

 private:
  L2InitConfig config_;
};

}  // namespace otec
