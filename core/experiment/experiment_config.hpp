#pragma once
#include <string>
#include <vector>

#include "core/common/config_schema.hpp"

namespace otec {

// `experiment`: the protocol (paper §4.3–4.6; docs/experiments.md) and the run matrix
// methods × λ × seeds (PPO runs once per seed; λ applies to the regularized methods).
struct ExperimentConfig {
  std::string protocol = "sequential";            // sequential | gradual | cyclic
  int transition_steps = 1024;                    // gradual: env steps at each task's end over which T_{j+1} takes over
  int cycles = 3;                                 // cyclic: passes over the task list
  int timesteps_per_task = 3000;                  // N: whole rollouts until ≥ N steps per task
  std::vector<int> seeds = {42, 43, 44, 45, 46};  // one run per seed (init, action noise, minibatch order)
  std::vector<std::string> methods = {"ppo", "ppo_ewc"};
  std::vector<double> lambda;  // strengths λ for every regularized method; empty: each method's own
  std::vector<double> ablation_lambda = {0.0, 1000.0, 5000.0, 10000.0};  // λ values of `ablate` (Table V)
  int eval_interval = 0;    // env steps between learning-curve evaluations; 0 = ppo.n_steps
  double sp_alpha = 0.5;    // α of J_SP = α·S + (1 − α)·P (Eq. 14)
  bool train_stats = true;  // write train_stats.csv: one row of diagnostics per update
  // Env steps between checkpoints within a task (at the first update boundary past each
  // multiple), beside the one at each task's end; 0: task ends only.
  int checkpoint_every = 0;
  bool gradual() const { return protocol == "gradual"; }
  int passes() const { return protocol == "cyclic" ? cycles : 1; }  // times the task list is trained
};

inline void describe(ConfigVisitor& v, ExperimentConfig& c) {
  v.field({"protocol",
           &c.protocol,
           "sequential (abrupt, known boundaries), gradual (each task fades into the next), cyclic (the task list "
           "repeated `cycles` times)",
           false,
           {"sequential", "gradual", "cyclic"}});
  v.field({"transition_steps", &c.transition_steps,
           "protocol gradual: env steps at the end of each task over which the next regime's share rises 0 → 1"});
  v.field({"cycles", &c.cycles, "protocol cyclic: how many times the task list is trained"});
  v.field({"timesteps_per_task", &c.timesteps_per_task, "N: env steps per task (whole rollouts, ≥ N)"});
  v.field({"seeds", &c.seeds, "seeds of the runs (init, action noise, minibatch order)"});
  v.field({"methods", &c.methods,
           "methods to run: ppo, ppo_ewc, ppo_online_ewc, ppo_l2, ppo_l2_init, ppo_mas, ppo_si, ppo_bc, ppo_agem, "
           "ppo_packnet, single_task, multitask, the controllers (otec-crl config --methods)"});
  v.field({"lambda", &c.lambda,
           "strengths λ of the regularized methods, one run set per value; [] = each method's own <section>.lambda"});
  v.field({"ablation_lambda", &c.ablation_lambda, "λ values `ablate` sweeps (Table V)"});
  v.field({"eval_interval", &c.eval_interval, "env steps between learning-curve evaluations; 0 = every rollout"});
  v.field({"sp_alpha", &c.sp_alpha, "α of J_SP = α·S + (1 − α)·P (Eq. 14)"});
  v.field(added_key({"train_stats", &c.train_stats,
                     "write train_stats.csv: per PPO update the losses, entropy, approx KL, clip fraction, explained "
                     "variance, gradient norm, the method's penalty and log σ"},
                    "true"));
  v.field(added_key({"checkpoint_every", &c.checkpoint_every,
                     "env steps between checkpoints within a task (during.nc, which --resume continues from); 0 = "
                     "at task ends only"},
                    "0"));
}

}  // namespace otec
