#pragma once
// The sections of the continual-learning methods beside EWC (docs/methods.md), each with its
// strength λ (used when experiment.lambda / --lambda is empty) and its own parameters. The
// strengths are the best average performance A of scripts/sweep_strengths.sh (paper regimes,
// seeds 100-109, never the reporting seeds 42-46).
#include <string>

#include "core/common/config_schema.hpp"

namespace otec {

// `l2`: λ·Σ(θ − θ*)² toward the parameters after the latest task.
struct L2Config {
  double lambda = 0.1;             // strength λ
  bool regularize_critic = false;  // also anchor the critic
  std::string combine = "add";     // add: Ω = number of tasks seen (Continual World's) | replace: Ω = 1
};

// `l2_init`: λ·Σ(θ − θ₀)² toward the initial parameters, from the first task on.
struct L2InitConfig {
  double lambda = 0.001;           // strength λ
  bool regularize_critic = false;  // also pull the critic
};

// `online_ewc`: EWC with one running Fisher F ← γ·F + F_k (Progress & Compress).
struct OnlineEwcConfig {
  double lambda = 10.0;                  // strength λ
  double decay = 0.9;                    // γ
  bool regularize_critic = false;        // also anchor the critic, importance (∂V/∂φ)²
  std::string estimate = "monte_carlo";  // monte_carlo | analytic, as ewc.estimate
};

// `mas`: Memory Aware Synapses, Ω = mean over states of |∂(‖μ(s)‖² + ‖log σ‖²)/∂θ|, summed over tasks.
struct MasConfig {
  double lambda = 1.0;             // strength λ
  bool regularize_critic = false;  // also anchor the critic, importance |∂V²/∂φ|
};

// `si`: Synaptic Intelligence, Ω += relu(ω / ((θ_end − θ_start)² + ξ)) with ω the path integral −Σ g·Δθ.
struct SiConfig {
  double lambda = 100.0;           // strength λ
  double damping = 0.1;            // ξ
  bool regularize_critic = false;  // also anchor the critic
};

// `bc`: behaviour-cloning replay, λ·mean over a memory minibatch of a distance between the policy
// and the one each state's task ended with.
struct BcConfig {
  double lambda = 0.01;       // strength λ
  int memory_per_task = 256;  // states kept of each task (cl.task_sample), with the actor's outputs then
  std::string loss = "mse";  // mse: ‖μ − μ*‖² + ‖log σ − log σ*‖² | kl: KL(π* ‖ π) of the Gaussians (ClonEx's)
};

// `agem`: A-GEM, the PPO gradient projected so it does not raise the actor's loss on a memory minibatch.
struct AgemConfig {
  int memory_per_task = 256;  // transitions kept of each task (cl.task_sample)
};

// `packnet`: PackNet (Mallya & Lazebnik 2018): per task a share of the free actor weights, pruned by
// magnitude, retrained, then frozen; each task evaluated with its own mask.
struct PackNetConfig {
  double retrain_fraction = 0.1;  // share of each task's env steps (whole rollouts) that retrain the kept weights
};

inline void describe(ConfigVisitor& v, PackNetConfig& c) {
  v.field({"retrain_fraction", &c.retrain_fraction,
           "share of each task's env steps, at its end, that retrain the kept weights after pruning (whole rollouts; "
           "Continual World's 0.1), in [0, 1)"});
}

inline void describe(ConfigVisitor& v, BcConfig& c) {
  v.field({"lambda", &c.lambda, "strength λ of ppo_bc when experiment.lambda is empty"});
  v.field({"memory_per_task", &c.memory_per_task,
           "states kept of each task as cl.task_sample says, with the actor's μ and log σ then (final_rollout: at "
           "most ppo.n_steps)"});
  v.field({"loss",
           &c.loss,
           "the distance to the remembered policy: mse (‖μ − μ*‖² + ‖log σ − log σ*‖²) or kl (KL(π* ‖ π) of the "
           "Gaussians, as ClonEx)",
           false,
           {"mse", "kl"}});
}
inline void describe(ConfigVisitor& v, AgemConfig& c) {
  v.field({"memory_per_task", &c.memory_per_task,
           "transitions (s, a, log π, advantage) kept of each task as cl.task_sample says (final_rollout: at most "
           "ppo.n_steps)"});
}

inline void describe(ConfigVisitor& v, L2Config& c) {
  v.field({"lambda", &c.lambda, "strength λ of ppo_l2 when experiment.lambda is empty"});
  v.field({"regularize_critic", &c.regularize_critic, "also anchor the critic"});
  v.field({"combine",
           &c.combine,
           "add: each task adds weight 1 (Ω = tasks seen, Continual World's); replace: Ω = 1 toward the latest anchor",
           false,
           {"add", "replace"}});
}
inline void describe(ConfigVisitor& v, L2InitConfig& c) {
  v.field({"lambda", &c.lambda, "strength λ of ppo_l2_init when experiment.lambda is empty"});
  v.field({"regularize_critic", &c.regularize_critic, "also pull the critic toward its initial parameters"});
}
inline void describe(ConfigVisitor& v, OnlineEwcConfig& c) {
  v.field({"lambda", &c.lambda, "strength λ of ppo_online_ewc when experiment.lambda is empty"});
  v.field({"decay", &c.decay, "γ of the running Fisher F ← γF + F_k, in [0, 1]"});
  v.field({"regularize_critic", &c.regularize_critic, "also anchor the critic, with importance (∂V/∂φ)²"});
  v.field({"estimate", &c.estimate, "the Fisher per state, as ewc.estimate", false, {"monte_carlo", "analytic"}});
}
inline void describe(ConfigVisitor& v, MasConfig& c) {
  v.field({"lambda", &c.lambda, "strength λ of ppo_mas when experiment.lambda is empty"});
  v.field({"regularize_critic", &c.regularize_critic, "also anchor the critic, with importance |∂V²/∂φ|"});
}
inline void describe(ConfigVisitor& v, SiConfig& c) {
  v.field({"lambda", &c.lambda, "strength λ of ppo_si when experiment.lambda is empty"});
  v.field({"damping", &c.damping, "ξ in Ω += relu(ω / ((θ_end − θ_start)² + ξ)), positive"});
  v.field({"regularize_critic", &c.regularize_critic, "also anchor the critic"});
}

}  // namespace otec
