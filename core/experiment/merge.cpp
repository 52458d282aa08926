#include "core/experiment/merge.hpp"

#include "core/common/errors.hpp"
#include "core/experiment/checkpoint.hpp"
#include "core/experiment/sweep.hpp"

namespace otec {
namespace {

bool same_run(const RunSpec& a, const RunSpec& b) {
  return a.method == b.method && a.lambda == b.lambda && a.seed == b.seed;
}

}  // namespace

MergedResults merge_results(std::vector<ResultSet> shards) {
  if (shards.empty()) throw InputError("merge: no shard directories given");
  const ResultSet& first = shards.front();
  const auto matrix = run_matrix(first.config);

  std::vector<const RunResult*> found(matrix.size(), nullptr);
  std::vector<std::filesystem::path> origin(matrix.size());
  for (const ResultSet& shard : shards) {
    if (shard.config_yaml != first.config_yaml) {
      throw InputError(shard.directory.string() + "/config.resolved.yaml differs from " + first.directory.string() +
                       "'s: these are shards of different experiments");
    }
    if (shard.regimes_text != first.regimes_text) {
      throw InputError(shard.directory.string() + "/regimes.csv differs from " + first.directory.string() +
                       "'s: the shards were built from different data");
    }
    for (const RunResult& run : shard.runs) {
      std::size_t i = 0;
      while (i < matrix.size() && !same_run(matrix[i], run.spec)) ++i;
      if (i == matrix.size()) {
        throw InputError(shard.directory.string() + ": run " + run.spec.label() + " is not in the config's run matrix");
      }
      if (found[i] != nullptr) {
        throw InputError("run " + run.spec.label() + " is in both " + origin[i].string() + " and " +
                         shard.directory.string());
      }
      found[i] = &run;
      origin[i] = shard.directory;
    }
  }
  MergedResults merged;
  merged.results.directory = first.directory;
  merged.results.config_yaml = first.config_yaml;
  merged.results.config = first.config;
  merged.results.regimes_text = first.regimes_text;
  merged.results.regimes = first.regimes;
  merged.results.reference = first.reference;
  for (std::size_t i = 0; i < matrix.size(); ++i) {
    if (found[i] == nullptr) {
      throw InputError("run " + matrix[i].label() + " is missing: none of the " + std::to_string(shards.size()) +
                       " shard directories has it");
    }
    merged.results.runs.push_back(*found[i]);
    merged.run_directory.push_back(origin[i]);
  }
  return merged;
}

void copy_checkpoints(const MergedResults& merged, const std::filesystem::path& out) {
  namespace fs = std::filesystem;
  for (std::size_t i = 0; i < merged.results.runs.size(); ++i) {
    const std::string name = run_directory_name(merged.results.runs[i].spec);
    const fs::path from = merged.run_directory[i] / "checkpoints" / name;
    if (!fs::exists(from)) continue;
    std::error_code ec;
    fs::create_directories(out / "checkpoints", ec);
    fs::copy(from, out / "checkpoints" / name, fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
    if (ec) throw RunError("cannot copy " + from.string() + ": " + ec.message());
  }
}

}  // namespace otec
