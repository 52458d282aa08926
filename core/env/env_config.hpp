#pragma once
#include <string>

#include "core/common/config_schema.hpp"

namespace otec {

// `env`: how actions become controls and the plant's pumping loss.
struct EnvConfig {
  std::string action_map = "affine";  // affine: (a+1)/2 ("scaled to operating ranges"); abs: |a| (reference code)
  double pumping_loss = 0.1;          // c of Eq. 4: P = ΔT̂·f·τ − c·f²
};

inline void describe(ConfigVisitor& v, EnvConfig& c) {
  v.field({"action_map",
           &c.action_map,
           "action [-1,1] to control [0,1]: affine ((a+1)/2) or abs (|a|)",
           false,
           {"affine", "abs"}});
  v.field({"pumping_loss", &c.pumping_loss, "c in P = ΔT̂·f·τ − c·f² (Eq. 4), > 0"});
}

}  // namespace otec
