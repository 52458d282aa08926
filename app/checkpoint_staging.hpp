#pragma once
// Checkpoints of a command go to OUT/.checkpoints.partial while it runs and replace
// OUT/checkpoints in one rename at the end (also after an interrupt), so a command that fails
// leaves the earlier checkpoints as they were. A command that fails (a full disk, a write
// error) keeps the staging area with the checkpoints it finished, for --resume. For --resume
// the staging area starts with hard links to the checkpoints already there (and keeps what a
// failed or killed command left in it).
#include <filesystem>

namespace otec::app {

class CheckpointStaging {
 public:
  CheckpointStaging(std::filesystem::path out, bool resume);
  ~CheckpointStaging();  // removes the staging area if it holds no checkpoint (and was not committed)
  CheckpointStaging(const CheckpointStaging&) = delete;
  CheckpointStaging& operator=(const CheckpointStaging&) = delete;

  const std::filesystem::path& directory() const { return staging_; }
  void commit();                         // staging → OUT/checkpoints
  std::size_t checkpoint_count() const;  // the finished checkpoint files in the staging area

 private:
  std::filesystem::path out_, staging_;
  bool committed_ = false;
};

}  // namespace otec::app
