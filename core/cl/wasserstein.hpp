#pragma once
// The 1-D Wasserstein (earth mover's) distance between two samples' empirical distributions,
// W1 = ∫ |F_a(x) − F_b(x)| dx (docs/experiments.md, `lambda_schedule: shift`: how far apart two
// regimes' ΔT̂ distributions are).
#include <vector>

namespace otec {

// Throws std::invalid_argument when either sample is empty.
double wasserstein_1d(std::vector<double> a, std::vector<double> b);

}  // namespace otec
