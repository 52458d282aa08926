#pragma once
// L2 (Continual World's baseline): λ·Σ Ω(θ − θ*)² toward the parameters after the latest task,
// every regularized parameter equally important: Ω = k after k tasks with `l2.combine: add`
// (Continual World's, whose penalty sums λ over the tasks seen), Ω = 1 with `replace`.
#include "core/cl/method_configs.hpp"
#include "core/cl/quadratic_penalty.hpp"

namespace otec {

class L2 final : public QuadraticPenalty {
 public:
  L2(double lambda, const L2Config& config) : QuadraticPenalty(lambda), config_(config) {}
  void end_task(const TaskEnd& task) override;

 private:
  L2Config config_;
};

}  // namespace otec
