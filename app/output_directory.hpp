#pragma once
// The output directory of a command: refused when it already holds results (unless
// --force), created otherwise.
#include <filesystem>
#include <string>

namespace otec::app {

// Throws InputError if `dir` exists and is not empty and `force` is false; with `force`,
// removes the files otec-crl writes there (not anything else). Creates `dir`.
void prepare_output_directory(const std::filesystem::path& dir, bool force);

}  // namespace otec::app
