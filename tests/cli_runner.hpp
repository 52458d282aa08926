#pragma once
// Runs the otec-crl binary as a user would and captures exit status, stdout and stderr.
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

}  // namespace otec::test
