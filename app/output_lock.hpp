#pragma once
// One writer per output directory: a command that writes into --out holds an exclusive
// advisory lock (flock) on the directory for its whole run. The kernel releases it when the
// process ends, however it ends (SIGKILL included), so no stale lock is ever left, and the
// lock leaves no file behind.
#include <filesystem>

namespace otec::app {

class OutputLock {
 public:
  // Locks `dir` (which must exist). Throws InputError "DIR is in use by PID N (command line)"
  // when another process holds it.
  explicit OutputLock(const std::filesystem::path& dir);
  ~OutputLock();
  OutputLock(OutputLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  OutputLock& operator=(OutputLock&&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace otec::app
