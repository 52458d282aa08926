#include "app/output_directory.hpp"

#include "core/common/errors.hpp"

namespace otec::app {

void prepare_output_directory(const std::filesystem::path& dir, bool force) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw InputError("--out " + dir.string() + ": exists and is not a directory");
    if (!fs::is_empty(dir, ec) && !force) {
      throw InputError("--out " + dir.string() + ": already holds results; use --force to overwrite them");
    }
    if (force) {
      for (const char* name : {"config.resolved.yaml", "regimes.csv", "rewards.csv", "forgetting.csv",
                               "stability_plasticity.csv", "learning_curves.csv", "summary.csv"}) {
        fs::remove(dir / name, ec);
      }
      fs::remove_all(dir / "checkpoints", ec);
    }
  }
  fs::create_directories(dir, ec);
  if (ec) throw RunError("cannot create output directory " + dir.string() + ": " + ec.message());
}

}  // namespace otec::app
