#pragma once
#include <vector>

#include "core/common/config_schema.hpp"

namespace otec {

// `experiment`: the sequential protocol (paper §4.3) and the runs to make.
struct ExperimentConfig {
  int timesteps_per_task = 3000;                  // N: training collects whole rollouts until ≥ N steps
  std::vector<int> seeds = {42, 43, 44, 45, 46};  // one run per seed (init, sampling, minibatch order)
};

inline void describe(ConfigVisitor& v, ExperimentConfig& c) {
  v.field({"timesteps_per_task", &c.timesteps_per_task, "N: env steps per task (whole rollouts, ≥ N)"});
  v.field({"seeds", &c.seeds, "seeds of the runs (init, action noise, minibatch order)"});
}

}  // namespace otec
