#include "tests/cli_runner.hpp"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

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

LineProcess::LineProcess(const std::string& args) {
  int in[2], out[2];
  REQUIRE(pipe(in) == 0);
  REQUIRE(pipe(out) == 0);
  pid_ = fork();
  REQUIRE(pid_ >= 0);
  if (pid_ == 0) {
    dup2(in[0], 0);
    dup2(out[1], 1);
    close(in[1]);
    close(out[0]);
    const std::string command = std::string("exec ") + OTEC_CRL_BIN + " " + args;
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(in[0]);
  close(out[1]);
  to_child_ = in[1];
  from_child_ = out[0];
}

LineProcess::~LineProcess() {
  if (pid_ > 0) finish();
}

void LineProcess::send(const std::string& line) {
  const std::string text = line + "\n";
  REQUIRE(write(to_child_, text.data(), text.size()) == static_cast<ssize_t>(text.size()));
}

std::string LineProcess::receive(double timeout_s) {
  for (;;) {
    const auto end = buffer_.find('\n');
    if (end != std::string::npos) {
      std::string line = buffer_.substr(0, end);
      buffer_.erase(0, end + 1);
      return line;
    }
    pollfd p{from_child_, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(timeout_s * 1000)) <= 0) return "";
    char chunk[4096];
    const ssize_t n = read(from_child_, chunk, sizeof chunk);
    if (n <= 0) return "";
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

int LineProcess::finish() {
  if (to_child_ >= 0) close(to_child_);
  to_child_ = -1;
  char chunk[4096];
  for (ssize_t n; (n = read(from_child_, chunk, sizeof chunk)) > 0;) buffer_.append(chunk, static_cast<std::size_t>(n));
  close(from_child_);
  int raw = 0;
  waitpid(pid_, &raw, 0);
  pid_ = -1;
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
}

void check_same_outputs(const std::filesystem::path& actual, const std::filesystem::path& expected) {
  for (const char* file : kResultFiles) {
    INFO(file);
    CHECK(slurp(actual / file) == slurp(expected / file));
  }
  for (const char* file : kTrainingFiles) {
    INFO(file);
    REQUIRE(std::filesystem::exists(actual / file));
    CHECK(slurp(actual / file) == slurp(expected / file));
  }
}

}  // namespace otec::test
