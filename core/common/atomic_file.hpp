#pragma once
// Writes a file under a temporary name in the same directory, fsyncs it, renames it into
// place and fsyncs the directory, so a reader never sees a half-written output file, an earlier
// file of that name stays as it was until the new one is complete, and once the call returns
// the new name survives a power loss (a rename lives in the directory, which the file's own
// fsync does not write; SQLite and PostgreSQL sync the directory for the same reason).
#include <filesystem>
#include <string>

namespace otec {

// Throws RunError naming the path and the system's reason (e.g. "No space left on device").
void write_file_atomically(const std::filesystem::path& target, const std::string& contents);

// Makes the names a directory holds durable (after a rename, a create or a remove in it).
// Throws RunError naming the directory.
void sync_directory(const std::filesystem::path& directory);

}  // namespace otec
