#pragma once
#include <string>

#include "core/common/config_schema.hpp"
#include "core/env/plant_config.hpp"

namespace otec {

// `env`: which plant, how actions become controls, and Eq. 4's pumping loss.
struct EnvConfig {
  std::string plant = "paper";        // paper: Eq. 4; open_cycle: the physical plant (section `plant`)
  std::string action_map = "affine";  // affine: (a+1)/2 ("scaled to operating ranges"); abs: |a| (reference code)
  double pumping_loss = 0.1;          // c of Eq. 4: P = ΔT̂·f·τ − c·f²
  // The open-cycle plant's constants: the config's top-level `plant` section (Config describes it).
  PlantConfig open_cycle;
  bool is_open_cycle() const { return plant == "open_cycle"; }
};

inline void describe(ConfigVisitor& v, EnvConfig& c) {
  v.field({"plant",
           &c.plant,
           "paper: Eq. 4's dimensionless power; open_cycle: kW of the physical plant (section plant, docs/plant.md)",
           false,
           {"paper", "open_cycle"}});
  v.field({"action_map",
           &c.action_map,
           "action [-1,1] to control [0,1]: affine ((a+1)/2) or abs (|a|)",
           false,
           {"affine", "abs"}});
  v.field({"pumping_loss", &c.pumping_loss, "c in P = ΔT̂·f·τ − c·f² (Eq. 4), > 0"});
}

}  // namespace otec
