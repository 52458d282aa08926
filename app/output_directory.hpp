#pragma once
// The output directory of a command: created, locked for the command's whole run (one writer
// at a time), and refused when it already holds results (unless --force or --resume).
#include <filesystem>
#include <string>

#include "app/output_lock.hpp"

namespace otec::app {

// Creates `dir` and locks it (InputError naming the PID and command line of a command that
// holds it already); throws InputError if it was not empty and `keep` (--force, --resume) is
// false. Removes nothing: results there are replaced file by file, each atomically, only once
// the new ones are complete. Hold the lock until the last write.
[[nodiscard]] OutputLock prepare_output_directory(const std::filesystem::path& dir, bool keep);

}  // namespace otec::app
