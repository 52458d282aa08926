#pragma once
// What a learner acts in: the static plant over one regime split (OtecEnv), the protocols'
// training stream (RegimeStream) and the plant's life (LifeEnv) all reset and step the same way,
// so PPO and SAC are written once against this interface.
#include "core/env/plant.hpp"

namespace otec {

struct StepInfo {
  double power = 0.0;      // the plant's first quantity: Eq. 4's P, or a physical plant's net kW
  ControlVector controls;  // the plant's controls in [0, 1], named by its actions
  double dt_hat = 0.0;
  PlantValues plant{};  // the plant's quantities, named by its quantities
};

struct StepResult {
  const float* observation = nullptr;  // observation_size floats; the last sample's after truncation
  double reward = 0.0;
  bool terminated = false;  // never: the plant has no terminal state
  bool truncated = false;   // end of the split's sequence
  StepInfo info;
};

class Environment {
 public:
  virtual ~Environment() = default;
  // A new episode's first observation (observation_size floats, valid until the next call).
  virtual const float* reset() = 0;
  // One step of `action` (one float per control of the plant).
  virtual StepResult step(const float* action) = 0;

 protected:
  Environment() = default;
  Environment(const Environment&) = default;
  Environment& operator=(const Environment&) = default;
};

}  // namespace otec
