#pragma once
// The run-selection flags shared by train, ablate and eval, and what they resolve to.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "core/experiment/config.hpp"

namespace otec::app {

// "42-46" or "42,43,45" → seeds; throws InputError naming --seeds.
std::vector<int> parse_seeds(const std::string& text);
// "ppo,ppo_ewc" → methods; throws InputError naming --methods.
std::vector<std::string> parse_methods(const std::string& text, const std::vector<std::string>& known);
// "0,1000,5000" → λ values ≥ 0; throws InputError naming --lambda.
std::vector<double> parse_lambdas(const std::string& text);
// "T1,T2" → names.
std::vector<std::string> split_list(const std::string& text);

struct RunSelection {
  std::string methods, lambdas, seeds;  // empty: the config's experiment section
  int threads = 0;                      // 0: all cores
  std::string shard;                    // "K/N": only the K-th of N slices of the run matrix
};

// A stable slice of the run matrix: run i (in run-matrix order) belongs to shard i mod N + 1.
struct Shard {
  int index = 1, count = 1;
};
// "2/4" → {2, 4}; throws InputError naming --shard.
Shard parse_shard(const std::string& text);
template <class T>
std::vector<T> select_shard(const std::vector<T>& runs, const Shard& shard) {
  std::vector<T> out;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(shard.count)) == shard.index - 1) out.push_back(runs[i]);
  }
  return out;
}

// The names of the known methods, and a help paragraph with one line of meaning each.
std::vector<std::string> method_names();
std::string methods_help();

void add_run_selection_options(CLI::App& sub, RunSelection& selection, bool with_methods);
// Writes the flags into the config's experiment section, so config.resolved.yaml says what ran.
void apply_run_selection(const RunSelection& selection, Config& config);
int thread_count(const RunSelection& selection);

}  // namespace otec::app
