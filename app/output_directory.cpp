#include "app/output_directory.hpp"

#include "core/common/errors.hpp"

namespace otec::app {

void prepare_output_directory(const std::filesystem::path& dir, bool keep) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw InputError("--out " + dir.string() + ": exists and is not a directory");
    if (!keep && !fs::is_empty(dir, ec)) {
      throw InputError("--out " + dir.string() + ": already holds results; use --force to overwrite them");
    }
  }
  fs::create_directories(dir, ec);
  if (ec) throw RunError("cannot create output directory " + dir.string() + ": " + ec.message());
}

}  // namespace otec::app
