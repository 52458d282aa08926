#pragma once
// Runs the otec-crl binary as a user would and captures exit status, stdout and stderr.
#include <filesystem>
#include <string>
#include <vector>

namespace otec::test {

struct CliResult {
  int status = -1;
  std::string out;
  std::string err;
  std::vector<std::string> err_lines() const;
};

// `args` is appended to the binary's path as shell words (quote them yourself).
CliResult run_cli(const std::string& args);
// A shell command line (sh -c), e.g. a script of scripts/.
CliResult run_shell(const std::string& command_line);
// Starts the binary with `args`, waits until the file `marker` exists (or the process ended),
// sends `signal` (INT, TERM) and returns the exit status and output.
CliResult interrupt_when(const std::string& args, const std::string& marker, const std::string& signal);

// Status 2, one error line naming `needle`, and nothing else on stderr but log lines
// (Catch2 checks, so call it inside a test case).
void expect_input_error(const CliResult& r, const std::string& needle);

// The result files train/ablate/merge write (docs/commands.md) and runs.csv, the run statuses.
inline constexpr const char* kResultFiles[] = {
    "config.resolved.yaml", "regimes.csv", "rewards.csv", "forgetting.csv",        "stability_plasticity.csv",
    "learning_curves.csv",  "summary.csv", "runs.csv",    "continual_metrics.csv", "task_metrics.csv"};
// Beside them from every run that trains (experiment.train_stats): the update diagnostics.
// The committed results written before them lack it, so the byte tests of results/ leave it out.
inline constexpr const char* kTrainingFiles[] = {"train_stats.csv"};

// A whole file as bytes ("" if it cannot be read), and text split into lines.
std::string slurp(const std::filesystem::path& path);
std::vector<std::string> lines(const std::string& text);

}  // namespace otec::test
