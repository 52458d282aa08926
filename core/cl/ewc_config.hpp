#pragma once
#include <string>

#include "core/common/config_schema.hpp"

namespace otec {

// `online_ewc`: EWC with one running Fisher F ← γ·F + F_k (Progress & Compress).
struct OnlineEwcConfig {
  double lambda = 10.0;                  // strength λ
  double decay = 0.9;                    // γ
  bool regularize_critic = false;        // also anchor the critic, importance (∂V/∂φ)²
  std::string estimate = "monte_carlo";  // monte_carlo | analytic, as ewc.estimate
};

inline void describe(ConfigVisitor& v, OnlineEwcConfig& c) {
  v.field({"lambda", &c.lambda, "strength λ of ppo_online_ewc when experiment.lambda is empty"});
  v.field({"decay", &c.decay, "γ of the running Fisher F ← γF + F_k, in [0, 1]"});
  v.field({"regularize_critic", &c.regularize_critic, "also anchor the critic, with importance (∂V/∂φ)²"});
  v.field({"estimate", &c.estimate, "the Fisher per state, as ewc.estimate", false, {"monte_carlo", "analytic"}});
}

// `ewc`: Elastic Weight Consolidation (paper §3.8, Eq. 11–12). A non-empty
// `experiment.lambda` (or --lambda) replaces `lambda`, so a sweep shares one config.
struct EwcConfig {
  std::string fisher = "sum";            // sum | replace | online | separate: how task Fishers combine
  std::string estimate = "monte_carlo";  // monte_carlo (one a ~ π per state, the paper's) | analytic
  double online_decay = 1.0;             // γ of online EWC: F ← γ·F + F_k
  bool regularize_critic = false;        // also anchor the critic (importance (∂V/∂φ)²)
  double lambda = 30.0;                  // strength λ (Eq. 12) when experiment.lambda is empty (sweep, seeds 100-109)
};

inline void describe(ConfigVisitor& v, EwcConfig& c) {
  v.field({"lambda", &c.lambda,
           "strength λ of ppo_ewc when experiment.lambda is empty (Eq. 12; configs/paper.yaml: the paper's 5000)"});
  v.field({"fisher",
           &c.fisher,
           "combining task Fishers: sum (F+F_k), replace (F_k), online (γF+F_k), separate",
           false,
           {"sum", "replace", "online", "separate"}});
  v.field({"estimate",
           &c.estimate,
           "the Fisher per state: monte_carlo ((∂ log π(a|s)/∂θ)² at one a ~ π, the paper's) or analytic (the "
           "Gaussian's exact Σ_d (∂μ_d/∂θ)²/σ_d², and 2 for each log σ)",
           false,
           {"monte_carlo", "analytic"}});
  v.field({"online_decay", &c.online_decay, "γ of fisher: online, in [0, 1]"});
  v.field({"regularize_critic", &c.regularize_critic, "also anchor the critic, with importance (∂V/∂φ)²"});
}

}  // namespace otec
