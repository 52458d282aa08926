#pragma once
// The output directory of a command: refused when it already holds results (unless
// --force or --resume), created otherwise.
#include <filesystem>
#include <string>

namespace otec::app {

// Throws InputError if `dir` exists and is not empty and `keep` (--force, --resume) is false.
// Creates `dir`; removes nothing: results there are replaced file by file, each atomically,
// only once the new ones are complete.
void prepare_output_directory(const std::filesystem::path& dir, bool keep);

}  // namespace otec::app
