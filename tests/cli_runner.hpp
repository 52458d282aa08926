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

// The binary with `args`, its standard input and output on pipes, for a conversation one line
// at a time (a streaming command must answer each line before it sees the next).
class LineProcess {
 public:
  explicit LineProcess(const std::string& args);
  ~LineProcess();
  LineProcess(const LineProcess&) = delete;
  LineProcess& operator=(const LineProcess&) = delete;
  void send(const std::string& line);  // the line and '\n'
  // The next line of its output without the '\n'; "" after `timeout_s` or at end of output.
  std::string receive(double timeout_s = 60.0);
  // Closes its input and waits: the exit status; its remaining output goes to rest().
  int finish();
  const std::string& rest() const { return buffer_; }

 private:
  int pid_ = -1, to_child_ = -1, from_child_ = -1;
  std::string buffer_;
};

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

// Every result file and training file of `expected` has the same bytes in `actual` (each
// checked on its own, named in the failure).
void check_same_outputs(const std::filesystem::path& actual, const std::filesystem::path& expected);

// A whole file as bytes ("" if it cannot be read), and text split into lines.
std::string slurp(const std::filesystem::path& path);
std::vector<std::string> lines(const std::string& text);

}  // namespace otec::test
