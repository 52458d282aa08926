#pragma once
// What the learner's fourth action means: the plant's cleaning decision, read once a day at
// life.cleaning_hour (life.cleaning_action). A table, so a new parametrization is one entry.
#include <string>
#include <vector>

#include "core/life/life_config.hpp"

namespace otec {

struct CleaningAction {
  const char* name;     // life.cleaning_action
  const char* meaning;  // one line for docs and --help
  // Whether `action` (in [−1, 1]) asks for a cleaning at a decision hour, the plant having run
  // `hours_since_cleaning` since the last one.
  bool (*asks)(float action, long hours_since_cleaning, const LifeConfig& life);
};

const std::vector<CleaningAction>& cleaning_actions();
// The entry named `name`; InputError naming life.cleaning_action if there is none.
const CleaningAction& cleaning_action_of(const std::string& name);

}  // namespace otec
