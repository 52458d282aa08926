#include "tests/cli_runner.hpp"

#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "tests/synthetic_netcdf.hpp"

namespace otec::test {
std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> CliResult::err_lines() const { return lines(err); }

void expect_input_error(const CliResult& r, const std::string& needle) {
  INFO(r.err);
  CHECK(r.status == 2);
  const auto lines = r.err_lines();
  REQUIRE(!lines.empty());
  CHECK(lines.back().rfind("otec-crl: error: ", 0) == 0);
  CHECK(lines.back().find(needle) != std::string::npos);
  int error_lines = 0;
  for (const auto& line : lines) error_lines += line.find("error") != std::string::npos ? 1 : 0;
  CHECK(error_lines == 1);
  CHECK(r.err.find("terminate") == std::string::npos);
}

CliResult run_cli(const std::string& args) { return run_shell(std::string(OTEC_CRL_BIN) + " " + args); }

CliResult run_shell(const std::string& command_line) {
  TempDir capture;
  const std::string out = capture.file("out"), err = capture.file("err");
  const std::string command = "(" + command_line + ") > " + out + " 2> " + err + " < /dev/null";
  const int raw = std::system(command.c_str());
  CliResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

CliResult interrupt_when(const std::string& args, const std::string& marker, const std::string& signal) {
  return run_shell(std::string(OTEC_CRL_BIN) + " " + args + " & pid=$!; while [ ! -e " + marker +
                   " ] && kill -0 $pid 2>/dev/null; do sleep 0.01; done; kill -" + signal + " $pid; wait $pid");
}

}  // namespace otec::test
