#pragma once
// The Table III analogue: regimes as a terminal table and as regimes.csv, and every sample
// as a features CSV.
#include <string>
#include <vector>

#include "core/experiment/protocol.hpp"

namespace otec {

// With the oracle and random references of each regime's splits (env config applied).
std::string regimes_table(const ExperimentData& data);
std::string regimes_csv(const ExperimentData& data);
std::string features_csv(const std::vector<Regime>& regimes);

}  // namespace otec
