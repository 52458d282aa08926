#pragma once
// The sections of the continual-learning methods beside EWC (docs/methods.md), each with its
// strength λ (used when experiment.lambda / --lambda is empty) and its own parameters. The
// strengths are the best average performance A of scripts/sweep_strengths.sh (paper regimes,
// seeds 100-109, never the reporting seeds 42-46).
#include "core/common/config_schema.hpp"

namespace otec {

// `l2`: λ·Σ(θ − θ*)² toward the parameters after the latest task.
struct L2Config {
  double lambda = 0.1;             // strength λ
  bool regularize_critic = false;  // also anchor the critic
};

// `l2_init`: λ·Σ(θ − θ₀)² toward the initial parameters, from the first task on.
struct L2InitConfig {
  double lambda = 0.001;           // strength λ
  bool regularize_critic = false;  // also pull the critic
};

// `online_ewc`: EWC with one running Fisher F ← γ·F + F_k (Progress & Compress).
struct OnlineEwcConfig {
  double lambda = 10.0;            // strength λ
  double decay = 0.9;              // γ
  bool regularize_critic = false;  // also anchor the critic, importance (∂V/∂φ)²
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

// `bc`: behaviour-cloning replay, λ·mean over a memory minibatch of ‖μ(s) − μ*(s)‖² + ‖log σ − log σ*‖².
struct BcConfig {
  double lambda = 0.01;       // strength λ
  int memory_per_task = 256;  // states kept from each task's final rollout (with the actor's outputs then)
};

// `agem`: A-GEM, the PPO gradient projected so it does not raise the actor's loss on a memory minibatch.
struct AgemConfig {
  int memory_per_task = 256;  // transitions kept from each task's final rollout
};

inline void describe(ConfigVisitor& v, BcConfig& c) {
  v.field({"lambda", &c.lambda, "strength λ of ppo_bc when experiment.lambda is empty"});
  v.field({"memory_per_task", &c.memory_per_task,
           "states kept from each task's final rollout, with the actor's μ and log σ then (at most ppo.n_steps)"});
}
inline void describe(ConfigVisitor& v, AgemConfig& c) {
  v.field({"memory_per_task", &c.memory_per_task,
           "transitions (s, a, log π, advantage) kept from each task's final rollout (at most ppo.n_steps)"});
}

inline void describe(ConfigVisitor& v, L2Config& c) {
  v.field({"lambda", &c.lambda, "strength λ of ppo_l2 when experiment.lambda is empty"});
  v.field({"regularize_critic", &c.regularize_critic, "also anchor the critic"});
}
inline void describe(ConfigVisitor& v, L2InitConfig& c) {
  v.field({"lambda", &c.lambda, "strength λ of ppo_l2_init when experiment.lambda is empty"});
  v.field({"regularize_critic", &c.regularize_critic, "also pull the critic toward its initial parameters"});
}
inline void describe(ConfigVisitor& v, OnlineEwcConfig& c) {
  v.field({"lambda", &c.lambda, "strength λ of ppo_online_ewc when experiment.lambda is empty"});
  v.field({"decay", &c.decay, "γ of the running Fisher F ← γF + F_k, in [0, 1]"});
  v.field({"regularize_critic", &c.regularize_critic, "also anchor the critic, with importance (∂V/∂φ)²"});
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
