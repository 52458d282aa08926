#include "app/output_directory.hpp"

#include "core/common/errors.hpp"

namespace otec::app {

OutputLock prepare_output_directory(const std::filesystem::path& dir, bool keep) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw InputError("--out " + dir.string() + ": exists and is not a directory");
  }
  const bool existed = fs::exists(dir, ec);
  fs::create_directories(dir, ec);
  if (ec) throw RunError("cannot create output directory " + dir.string() + ": " + ec.message());
  OutputLock lock(dir);  // first, so that a second writer hears of the first, not of its files
  if (!keep && existed && !fs::is_empty(dir, ec)) {
    throw InputError("--out " + dir.string() + ": already holds results; use --force to overwrite them");
  }
  return lock;
}

}  // namespace otec::app
