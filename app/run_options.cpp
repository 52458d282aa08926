#include "app/run_options.hpp"

#include <algorithm>
#include <charconv>
#include <sstream>
#include <thread>

#include "core/common/errors.hpp"
#include "core/common/format.hpp"
#include "core/experiment/method_table.hpp"

namespace otec::app {
namespace {

bool parse_int(const std::string& s, int& value) {
  const auto* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, value);
  return ec == std::errc() && ptr == end && !s.empty();
}

}  // namespace

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

std::vector<int> parse_seeds(const std::string& text) {
  const std::string usage = "--seeds " + text + ": expected a range like 42-46 or a list like 42,43 of seeds >= 0";
  std::vector<int> seeds;
  if (text.empty()) throw InputError(usage);
  const auto dash = text.find('-');
  if (dash != std::string::npos && text.find(',') == std::string::npos) {
    int first = 0, last = 0;
    if (!parse_int(text.substr(0, dash), first) || !parse_int(text.substr(dash + 1), last) || first < 0 ||
        last < first) {
      throw InputError(usage);
    }
    for (int s = first; s <= last; ++s) seeds.push_back(s);
    return seeds;
  }
  for (const auto& item : split_list(text)) {
    int s = 0;
    if (!parse_int(item, s) || s < 0) throw InputError(usage);
    seeds.push_back(s);
  }
  return seeds;
}

std::vector<std::string> parse_methods(const std::string& text, const std::vector<std::string>& known) {
  std::vector<std::string> methods = split_list(text);
  if (methods.empty()) throw InputError("--methods: expected a list like " + join(known, ","));
  for (const auto& m : methods) {
    if (std::find(known.begin(), known.end(), m) == known.end()) {
      throw InputError("--methods: unknown method '" + m + "' (known: " + join(known, ", ") + ")");
    }
  }
  return methods;
}

std::vector<double> parse_lambdas(const std::string& text) {
  std::vector<double> out;
  for (const auto& item : split_list(text)) {
    double value = 0.0;
    const auto* end = item.data() + item.size();
    auto [ptr, ec] = std::from_chars(item.data(), end, value);
    if (item.empty() || ec != std::errc() || ptr != end || !(value >= 0.0) || value > 1e30) {
      throw InputError("--lambda " + text + ": expected a list of numbers >= 0, like 0,1000,5000");
    }
    out.push_back(value);
  }
  if (out.empty()) throw InputError("--lambda: expected a list of numbers >= 0, like 0,1000,5000");
  return out;
}

Shard parse_shard(const std::string& text) {
  const std::string usage = "--shard " + text + ": expected K/N with 1 <= K <= N, like 1/4";
  const auto slash = text.find('/');
  Shard shard;
  if (slash == std::string::npos || !parse_int(text.substr(0, slash), shard.index) ||
      !parse_int(text.substr(slash + 1), shard.count) || shard.count < 1 || shard.index < 1 ||
      shard.index > shard.count) {
    throw InputError(usage);
  }
  return shard;
}

std::vector<std::string> method_names() {
  std::vector<std::string> names;
  for (const auto& m : known_methods()) names.push_back(m.name);
  return names;
}

std::string methods_help() {
  std::string text = "Methods (--methods; strength λ and parameters in the config section named):\n";
  for (const auto& m : known_methods()) {
    text += "  " + m.name + std::string(16 - std::min<std::size_t>(15, m.name.size()), ' ') +
            (m.section.empty() ? "" : "[" + m.section + "] ") + m.meaning + "\n";
  }
  return text;
}

void add_run_selection_options(CLI::App& sub, RunSelection& selection, bool with_methods) {
  if (with_methods)
    sub.add_option("--methods", selection.methods,
                   "methods, e.g. ppo,ppo_ewc,ppo_si (default: experiment.methods; the list is below)");
  sub.add_option("--lambda", selection.lambdas,
                 with_methods ? "strengths of the regularized methods, e.g. 0,1000,5000 (default: experiment.lambda, "
                                "or each method's own <section>.lambda)"
                              : "strengths to sweep, e.g. 0,1000,5000,10000 (default: experiment.ablation_lambda)");
  sub.add_option("--seeds", selection.seeds, "seeds: a range 42-46 or a list 42,43 (default: experiment.seeds)");
  sub.add_option("--threads", selection.threads, "runs in parallel (default: all cores)")
      ->check(CLI::Validator(
          [](const std::string& text) {
            int value = 0;
            return parse_int(text, value) && value >= 1 ? std::string()
                                                        : "expected a whole number of threads >= 1, got '" + text + "'";
          },
          "INT >= 1"));
  sub.add_option("--shard", selection.shard,
                 "K/N: run only the K-th of N stable slices of the run matrix (merge the outputs with `merge`)");
}

void apply_run_selection(const RunSelection& selection, Config& config) {
  if (!selection.methods.empty()) config.experiment.methods = parse_methods(selection.methods, method_names());
  // After --methods: a config listing the references may still run its other methods under a protocol.
  const std::string problem = protocol_method_problem(config.experiment);
  if (!problem.empty())
    throw InputError((selection.methods.empty() ? "experiment.methods: " : "--methods: ") + problem);
  if (!selection.lambdas.empty()) config.experiment.lambda = parse_lambdas(selection.lambdas);
  if (!selection.seeds.empty()) config.experiment.seeds = parse_seeds(selection.seeds);
}

int thread_count(const RunSelection& selection) {
  if (selection.threads > 0) return selection.threads;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace otec::app
