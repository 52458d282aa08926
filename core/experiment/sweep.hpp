#pragma once
// The run matrix (methods × λ × seeds) and its execution on a pool of threads. Each run is
// single-threaded and writes only its own result slot, so the results — and every CSV made
// from them — are the same whatever the thread count.
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "core/experiment/method_table.hpp"
#include "core/experiment/protocol.hpp"

namespace otec {

// PPO once per seed (λ = 0); a regularized method once per λ per seed, λ from
// experiment.lambda or, when that is empty, the method's own strength. Order: method, λ, seed.
std::vector<RunSpec> run_matrix(const Config& config);

// Runs every spec on all tasks; `observer` may be called from several threads at once.
// `resume[i]`, if given and set, is where run i picks up. A run that fails numerically or is
// interrupted comes back with that status; the others go on (after observer.stop, none start).
std::vector<RunResult> run_sweep(const Config& config, const ExperimentData& data, const std::vector<RunSpec>& specs,
                                 const std::vector<std::size_t>& tasks, int threads, const RunObserver& observer,
                                 const std::vector<std::optional<ResumePoint>>* resume = nullptr);

}  // namespace otec
