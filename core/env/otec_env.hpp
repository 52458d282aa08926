#pragma once
// The gym-style OTEC environment over one regime split (paper §3.2, §4.2): an episode is one
// pass over the split's samples; step t scores the action at sample t and observes sample
// t+1; after the last sample the episode is truncated (a time limit, not a terminal state).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "core/env/env_config.hpp"
#include "core/env/environment.hpp"
#include "core/env/plant.hpp"
#include "core/env/power_model.hpp"
#include "core/sst/regime.hpp"

namespace otec {

enum class Split { train, eval };

// One split of a regime in the form the agent sees: standardized observations as a
// (features × samples) matrix, ΔT̂ per sample, and the warm (the window's mean SST) and cold
// water temperatures the physical plants take.
struct RegimeSplit {
  std::string regime;
  RewardConfig reward;
  Eigen::MatrixXf observations;  // observation_size × length
  std::vector<double> dt_hat;
  std::vector<double> warm, cold;  // °C
  Eigen::Index length() const { return observations.cols(); }
  SampleConditions conditions(std::size_t t) const { return {dt_hat[t], warm[t], cold[t]}; }
};

// `cold_feature`: a fifth observation row, the window's standardized T_c (features.cold_water).
RegimeSplit make_split(const Regime& regime, Split split, bool cold_feature = false);

class OtecEnv final : public Environment {
 public:
  OtecEnv(const RegimeSplit& split, const EnvConfig& config);
  const float* reset() override;
  StepResult step(const float* action) override;
  // Puts the episode at sample `position` (a resumed multitask run continues each regime there).
  const float* seek(Eigen::Index position);
  Eigen::Index length() const { return split_.length(); }
  Eigen::Index position() const { return t_; }

 private:
  const RegimeSplit& split_;
  EnvConfig config_;  // a copy: cheap, and an env may outlive the config it was made from
  ActionMap map_;
  const PlantInfo* plant_;  // resolved once: an entry of the static plant table
  Eigen::Index t_ = 0;
};

// The plant's controls for a policy's action (one float per control), by env.action_map.
ControlVector controls_of(const float* action, const EnvConfig& config);

// Mean per-step reward of deterministic controls (Eq. 15) for actions (action size × length).
double mean_reward(const RegimeSplit& split, const Eigen::Ref<const Eigen::MatrixXf>& actions, const EnvConfig& config);
double mean_oracle_reward(const RegimeSplit& split, const EnvConfig& config);
double mean_random_reward(const RegimeSplit& split, const EnvConfig& config);
// The same per sample: the oracle's reward, and the mean reward of uniform random controls.
std::vector<double> oracle_rewards(const RegimeSplit& split, const EnvConfig& config);
std::vector<double> random_rewards(const RegimeSplit& split, const EnvConfig& config);
double mean_of(const std::vector<double>& values);  // Σ in order / n

// A physical plant's reported quantities (PlantInfo::reported_names) under deterministic
// controls, each the mean per sample of the split.
using PlantMeans = std::vector<double>;
PlantMeans mean_plant_output(const RegimeSplit& split, const Eigen::Ref<const Eigen::MatrixXf>& actions,
                             const EnvConfig& config);
// The oracle's mean net power, kW: a physical plant's first quantity at its best controls per sample.
double mean_oracle_net_kw(const RegimeSplit& split, const EnvConfig& config);

}  // namespace otec
