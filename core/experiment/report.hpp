#pragma once
// report.md: Tables III–VII of the paper in its layout, our mean ± std (n seeds) from the
// CSVs beside the published values, with the oracle and normalized score for each reward,
// Welch's t-test p for PPO vs PPO+EWC and the forgetting reduction in percent (§5.4); then
// the methods table (docs/methods.md) with bootstrap intervals and Welch's p against PPO.
#include <optional>
#include <string>

#include "core/experiment/results_io.hpp"

namespace otec {

struct ReportInput {
  ResultSet train;                    // train's output: ppo and ppo_ewc
  std::optional<ResultSet> ablation;  // ablate's output, for Table V
};

// One table (3..7 the paper's, 8 the methods) in Markdown, with its caption; throws InputError for another number.
std::string report_table(const ReportInput& input, int table);
// The whole report: a preamble, every table, the figures.
std::string report_markdown(const ReportInput& input);

}  // namespace otec
