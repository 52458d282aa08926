#pragma once
// `cl`: when a method consolidates and how strongly (docs/experiments.md). At known task
// boundaries (the paper's protocol), when a change detector on the observed SST fires, or
// every fixed number of env steps; at the configured strength, or scaled by how far the
// regime moved.
#include <cstdint>
#include <string>

#include "core/common/config_schema.hpp"

namespace otec {

// `cl.detector`: the Page–Hinkley test on the raw window-mean SST (°C) of the served samples. The
// defaults found every boundary of the paper regimes with no false alarm, sequential and gradual,
// on seed 100 (docs/experiments.md, "Non-stationary protocols").
struct DetectorConfig {
  double delta = 1.5;        // tolerated drift of the mean per sample, °C
  double threshold = 200.0;  // cumulative deviation that signals a change, °C
  int min_gap = 512;         // samples after an alarm during which the detector stays quiet
};

struct ConsolidationConfig {
  std::string consolidate = "boundary";      // boundary | detected | interval
  int consolidate_every = 3072;              // interval: env steps between consolidations
  std::string lambda_schedule = "constant";  // constant | shift
  DetectorConfig detector;
  std::string task_sample = "reservoir";  // reservoir | final_rollout: what importance and memories are taken from
  int importance_sample = 2048;           // states of the reservoir EWC, online EWC and MAS estimate importance on
  bool at_boundaries() const { return consolidate == "boundary"; }
  bool detected() const { return consolidate == "detected"; }
  bool shift_schedule() const { return lambda_schedule == "shift"; }
};

inline void describe(ConfigVisitor& v, DetectorConfig& c) {
  v.field({"delta", &c.delta, "Page–Hinkley δ: drift of the SST mean tolerated per sample, °C"});
  v.field({"threshold", &c.threshold, "Page–Hinkley threshold: cumulative SST deviation that signals a change, °C"});
  v.field({"min_gap", &c.min_gap, "samples after an alarm during which the detector stays quiet"});
}

inline void describe(ConfigVisitor& v, ConsolidationConfig& c) {
  v.field({"consolidate",
           &c.consolidate,
           "when the regularizer consolidates: boundary (known task ends), detected (cl.detector fires), interval "
           "(every consolidate_every env steps)",
           false,
           {"boundary", "detected", "interval"}});
  v.field({"consolidate_every", &c.consolidate_every, "consolidate: interval — env steps between consolidations"});
  v.field({"lambda_schedule",
           &c.lambda_schedule,
           "constant: λ throughout; shift: λ·W1(previous, next ΔT̂)/mean W1 after each consolidation",
           false,
           {"constant", "shift"}});
  v.field({"task_sample",
           &c.task_sample,
           "what EWC, online EWC and MAS estimate importance on and BC and A-GEM remember: reservoir (a uniform sample "
           "of every rollout since the last consolidation) or final_rollout (the last rollout alone, the paper's EWC)",
           false,
           {"reservoir", "final_rollout"}});
  v.field({"importance_sample", &c.importance_sample,
           "cl.task_sample: reservoir — states EWC, online EWC and MAS keep for their importance"});
  v.section("detector", "Page–Hinkley change detector (consolidate: detected)",
            [&c](ConfigVisitor& s) { describe(s, c.detector); });
}

}  // namespace otec
