// Inputs the fuzzers once flagged (tests/fuzz/regressions/): each must give a clean InputError
// naming the file, and quickly (no giant allocation, no library crash).
#include <catch2/catch.hpp>
#include <filesystem>

#include "core/common/errors.hpp"
#include "core/sst/sst_catalog.hpp"

TEST_CASE("inputs the NetCDF fuzzer found are clean input errors", "[sst][fuzz]") {
  const std::filesystem::path dir = std::filesystem::path(OTEC_SOURCE_DIR) / "tests/fuzz/regressions";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".nc") continue;
    ++files;
    INFO(entry.path().filename().string());
    try {
      (void)otec::open_sst_catalog({entry.path().string(), ""});
      FAIL("read a corrupt file without an error");
    } catch (const otec::InputError& e) {
      CHECK(std::string(e.what()).rfind(entry.path().string(), 0) == 0);
    }
  }
  CHECK(files >= 3);
}
