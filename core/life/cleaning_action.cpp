#include "core/life/cleaning_action.hpp"

#include <algorithm>

#include "core/common/errors.hpp"

namespace otec {
namespace {

// A yes/no decision from a continuous output: the squashed action above 0.5.
bool threshold_asks(float action, long, const LifeConfig&) { return action > 0.5F; }

// The run length asked for, [−1, 1] mapped linearly onto [shortest, longest] days: the
// decision's effect on the return changes smoothly with the action, where a threshold's jumps
// at 0.5. The plant is cleaned at the first decision hour once it has run that long.
bool interval_asks(float action, long hours_since_cleaning, const LifeConfig& life) {
  const double share = (std::clamp(static_cast<double>(action), -1.0, 1.0) + 1.0) / 2.0;
  const std::vector<double>& days = life.cleaning_interval_days;
  const double run_days = days[0] + share * (days[1] - days[0]);
  return static_cast<double>(hours_since_cleaning) >= 24.0 * run_days;
}

}  // namespace

const std::vector<CleaningAction>& cleaning_actions() {
  static const std::vector<CleaningAction> table = {
      {"threshold", "clean when the action is above 0.5 at the decision hour", threshold_asks},
      {"interval", "the action is the run between cleanings, over life.cleaning_interval_days", interval_asks},
  };
  return table;
}

const CleaningAction& cleaning_action_of(const std::string& name) {
  for (const CleaningAction& a : cleaning_actions()) {
    if (a.name == name) return a;
  }
  throw InputError("life.cleaning_action: '" + name + "' is not threshold or interval");
}

}  // namespace otec
