#pragma once
// The Table III analogue: regimes as a terminal table and as regimes.csv, and every sample
// as a features CSV.
#include <string>
#include <vector>

#include "core/sst/regime.hpp"

namespace otec {

std::string regimes_table(const std::vector<Regime>& regimes);
std::string regimes_csv(const std::vector<Regime>& regimes);
std::string features_csv(const std::vector<Regime>& regimes);

}  // namespace otec
