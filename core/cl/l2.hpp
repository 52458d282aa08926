#pragma once
// L2 (Continual World's baseline): λ·Σ Ω(θ − θ*)² toward the parameters after the latest task,
// every regularized parameter equally important: Ω = k after k tasks with `l2.combine: add`
// (Continual World's, whose penalty sums λ over the tasks seen), Ω = 1 with `replace`.
#include <string>

#include "core/cl/quadratic_penalty.hpp"
#include "core/common/config_schema.hpp"

namespace otec {

// `l2`: λ·Σ(θ − θ*)² toward the parameters after the latest task.
struct L2Config {
  double lambda = 0.1;             // strength λ
  bool regularize_critic = false;  // also anchor the critic
  std::string combine = "add";     // add: Ω = number of tasks seen (Continual World's) | replace: Ω = 1
};

inline void describe(ConfigVisitor& v, L2Config& c) {
  v.field({"lambda", &c.lambda, "strength λ of ppo_l2 when experiment.lambda is empty"});
  v.field({"regularize_critic", &c.regularize_critic, "also anchor the critic"});
  v.field({"combine",
           &c.combine,
           "add: each task adds weight 1 (Ω = tasks seen, Continual World's); replace: Ω = 1 toward the latest anchor",
           false,
           {"add", "replace"}});
}

class L2 final : public QuadraticPenalty {
 public:
  L2(double lambda, const L2Config& config) : QuadraticPenalty(lambda), config_(config) {}
  void end_task(const TaskEnd& task) override;

 private:
  L2Config config_;
};

}  // namespace otec
