#pragma once
// Checkpoints of a command go to OUT/.checkpoints.partial while it runs and replace
// OUT/checkpoints in one rename at the end (also after an interrupt), so a command that fails
// leaves the earlier checkpoints as they were. For --resume the staging area starts with hard
// links to the checkpoints already there (and keeps what an unclean stop left in it).
#include <filesystem>

namespace otec::app {

class CheckpointStaging {
 public:
  CheckpointStaging(std::filesystem::path out, bool resume);
  ~CheckpointStaging();  // removes the staging area unless committed
  CheckpointStaging(const CheckpointStaging&) = delete;
  CheckpointStaging& operator=(const CheckpointStaging&) = delete;

  const std::filesystem::path& directory() const { return staging_; }
  void commit();  // staging → OUT/checkpoints

 private:
  std::filesystem::path out_, staging_;
  bool committed_ = false;
};

}  // namespace otec::app
