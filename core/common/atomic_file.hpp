#pragma once
// Writes a file under a temporary name in the same directory, fsyncs it and renames it into
// place, so a reader never sees a half-written output file and an earlier file of that name
// stays as it was until the new one is complete.
#include <filesystem>
#include <string>

namespace otec {

// Throws RunError naming the path and the system's reason (e.g. "No space left on device").
void write_file_atomically(const std::filesystem::path& target, const std::string& contents);

}  // namespace otec
