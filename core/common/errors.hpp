#pragma once
// Error types of otec-crl. `main` catches them once and maps them to exit codes:
// InputError -> 2 (the user must fix a file, key or flag), anything else -> 1.
#include <stdexcept>
#include <string>

namespace otec {

// A problem with what the user gave us: a config file, a data file, a flag.
// The message is one line and names the file, key or flag.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// A run that failed while computing (numerical failure, I/O failure on output).
class RunError : public std::runtime_error {
 public:
  explicit RunError(const std::string& message) : std::runtime_error(message) {}
};

// A run whose numbers stopped being finite (divergence): that run fails, the others go on.
class NumericalError : public RunError {
 public:
  explicit NumericalError(const std::string& message) : RunError(message) {}
};

// A run stopped at a step boundary because the user asked (SIGINT/SIGTERM); not a failure.
class RunInterrupted : public std::runtime_error {
 public:
  RunInterrupted() : std::runtime_error("interrupted") {}
};

}  // namespace otec
