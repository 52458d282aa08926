#include "app/checkpoint_staging.hpp"

#include "core/common/atomic_file.hpp"
#include "core/common/errors.hpp"

namespace otec::app {

namespace fs = std::filesystem;

CheckpointStaging::CheckpointStaging(fs::path out, bool resume)
    : out_(std::move(out)), staging_(out_ / ".checkpoints.partial") {
  std::error_code ec;
  if (!resume) fs::remove_all(staging_, ec);
  fs::create_directories(staging_, ec);
  if (ec) throw RunError("cannot create " + staging_.string() + ": " + ec.message());
  sync_directory(out_);
  const fs::path final_dir = out_ / "checkpoints";
  if (!resume || !fs::exists(final_dir, ec)) return;
  for (const auto& entry : fs::recursive_directory_iterator(final_dir, ec)) {
    const fs::path target = staging_ / fs::relative(entry.path(), final_dir);
    if (entry.is_directory()) {
      fs::create_directories(target, ec);
    } else if (!fs::exists(target)) {
      fs::create_hard_link(entry.path(), target, ec);
      if (ec) fs::copy_file(entry.path(), target, ec);
    }
    if (ec) throw RunError("cannot stage " + entry.path().string() + ": " + ec.message());
  }
}

CheckpointStaging::~CheckpointStaging() {
  if (committed_ || checkpoint_count() > 0) return;  // what a failed command finished is kept for --resume
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

std::size_t CheckpointStaging::checkpoint_count() const {
  std::size_t count = 0;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(staging_, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    count += it->is_regular_file(ec) && it->path().extension() == ".nc" ? 1 : 0;
  }
  return count;
}

void CheckpointStaging::commit() {
  const fs::path final_dir = out_ / "checkpoints", old = out_ / ".checkpoints.old";
  std::error_code ec;
  fs::remove_all(old, ec);
  if (fs::exists(final_dir, ec)) {
    fs::rename(final_dir, old, ec);
    if (ec) throw RunError("cannot move " + final_dir.string() + " aside: " + ec.message());
  }
  fs::rename(staging_, final_dir, ec);
  if (ec) throw RunError("cannot rename " + staging_.string() + " to " + final_dir.string() + ": " + ec.message());
  sync_directory(out_);  // the two renames, before the old checkpoints go
  fs::remove_all(old, ec);
  committed_ = true;
}

}  // namespace otec::app
