#pragma once
// Combines the outputs of `train`/`ablate --shard K/N` into the results of the whole run
// matrix: the same runs in run-matrix order, hence the same CSV bytes as one unsharded run.
#include <filesystem>
#include <vector>

#include "core/experiment/results_io.hpp"

namespace otec {

struct MergedResults {
  ResultSet results;                                 // the first shard's config and regimes, every run
  std::vector<std::filesystem::path> run_directory;  // per run: the shard directory it came from
};

// Throws InputError when the shards belong to different experiments (config or regimes
// differ), when a run appears twice, or when a run of the matrix is missing.
MergedResults merge_results(std::vector<ResultSet> shards);

// Copies each run's checkpoints/<run>/ from its shard into `out`/checkpoints/.
void copy_checkpoints(const MergedResults& merged, const std::filesystem::path& out);

}  // namespace otec
