// libFuzzer target: bytes → a temporary file → the NetCDF SST reader and the feature windows
// over the whole globe → a field or a clean InputError. Anything else is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "core/common/errors.hpp"
#include "core/sst/box_field.hpp"
#include "core/sst/regime.hpp"
#include "core/sst/sst_catalog.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/otec-fuzz-netcdf-" + std::to_string(::getpid()) + ".nc";
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) return 0;
  std::fwrite(data, 1, size, file);
  std::fclose(file);
  try {
    const otec::SstCatalog catalog = otec::open_sst_catalog({path, ""});
    otec::RegimeConfig regime;
    regime.name = "globe";
    regime.region = {{-90.0, 90.0}, {-180.0, 180.0}};
    const auto steps = otec::select_time_steps(catalog, regime);
    const otec::BoxField box = otec::read_box(catalog, regime.region, steps);
    otec::RegimeStats stats;
    (void)otec::window_samples(box, otec::FeatureConfig{}, 4.5, stats);
  } catch (const otec::InputError&) {
  }
  return 0;
}
