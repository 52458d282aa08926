#pragma once
// `sac`: Soft Actor-Critic's hyperparameters (Haarnoja et al. 2018, "Soft Actor-Critic
// Algorithms and Applications", arXiv 1812.05905), defaults as Continual World's SAC sets them
// (Wołczyk et al. 2021, continualworld/sac/sac.py). The networks' widths and activation are
// network.hidden and network.activation, shared with PPO.
#include <string>

#include "core/common/config_schema.hpp"

namespace otec {

struct SacConfig {
  double learning_rate = 1e-3;     // Adam step size of the actor, the critics and log α
  int batch_size = 128;            // transitions per gradient step
  int buffer_size = 1000000;       // the replay buffer's capacity in transitions
  std::string replay = "reset";    // reset (emptied at each task), keep (one FIFO over tasks), reservoir
  double gamma = 0.99;             // discount γ
  double polyak = 0.995;           // target ← polyak·target + (1 − polyak)·critic after each step
  int start_steps = 10000;         // uniform random actions for each task's first steps
  int update_after = 1000;         // env steps of a task before its first gradient step
  int update_every = 50;           // env steps between update blocks of as many gradient steps
  double initial_log_alpha = 1.0;  // log α at the start (Continual World: 1)
  double target_entropy = -1.0;    // entropy target per control: H̄ = this × controls (−1: −dim A)
  double adam_eps = 1e-8;          // Adam ε
  double max_grad_norm = 0.0;      // global-norm clip of each loss's gradient; 0 = none
};

// Every key is an added one: configs without a `sac` section keep their resolved bytes.
inline void describe(ConfigVisitor& v, SacConfig& c) {
  v.field(added_key({"learning_rate", &c.learning_rate, "Adam step size of actor, critics and log α"}, "0.001"));
  v.field(added_key({"batch_size", &c.batch_size, "transitions per gradient step"}, "128"));
  v.field(added_key({"buffer_size", &c.buffer_size, "replay buffer capacity (transitions)"}, "1000000"));
  v.field(added_key({"replay",
                     &c.replay,
                     "replay buffer across tasks: reset (emptied at each task start), keep (one FIFO "
                     "buffer), reservoir (a uniform sample of every transition seen)",
                     false,
                     {"reset", "keep", "reservoir"}},
                    "reset"));
  v.field(added_key({"gamma", &c.gamma, "discount factor γ"}, "0.99"));
  v.field(added_key({"polyak", &c.polyak, "target-network averaging: target ← p·target + (1−p)·critic"}, "0.995"));
  v.field(added_key({"start_steps", &c.start_steps, "uniform random actions for each task's first steps"}, "10000"));
  v.field(added_key({"update_after", &c.update_after, "env steps of a task before its first update"}, "1000"));
  v.field(added_key({"update_every", &c.update_every, "env steps per update block of as many gradient steps"}, "50"));
  v.field(added_key({"initial_log_alpha", &c.initial_log_alpha, "initial log α of the entropy temperature"}, "1"));
  v.field(added_key({"target_entropy", &c.target_entropy, "entropy target per control (−1: H̄ = −dim A)"}, "-1"));
  v.field(added_key({"adam_eps", &c.adam_eps, "Adam ε"}, "1e-08"));
  v.field(added_key({"max_grad_norm", &c.max_grad_norm, "global-norm clip of each loss's gradient; 0 = none"}, "0"));
}

}  // namespace otec
