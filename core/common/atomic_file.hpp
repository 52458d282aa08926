#pragma once
// Writes a file under a temporary name in the same directory and renames it into place
// on commit(), so a reader never sees a half-written output file.
#include <filesystem>
#include <fstream>
#include <string>

namespace otec {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();  // removes the temporary file if commit() was not reached

  std::ostream& stream() { return out_; }
  const std::filesystem::path& temporary_path() const { return temp_; }
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  std::ofstream out_;
  bool committed_ = false;
};

// Whole-file convenience: writes `contents` atomically.
void write_file_atomically(const std::filesystem::path& target, const std::string& contents);

}  // namespace otec
