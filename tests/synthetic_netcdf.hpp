#pragma once
// Writes small NetCDF files in the layouts real SST products use, for the reader tests.
#include <netcdf.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace otec::test {

struct SyntheticSst {
  std::string path;
  int format = NC_CLOBBER;  // NC_CLOBBER (classic) or NC_CLOBBER | NC_NETCDF4
  bool deflate = false;
  std::string lat_name = "lat", lon_name = "lon", time_name = "time";
  std::vector<double> lat, lon, time;
  std::string lat_units = "degrees_north", lon_units = "degrees_east";
  std::string time_units = "days since 2000-01-01";
  std::string calendar;  // empty: no attribute
  bool zlev = false;     // time × zlev × lat × lon
  bool lon_before_lat = false;
  bool time_dimension = true;  // false: a scalar time variable and a lat × lon field
  bool with_lat_coordinate = true;
  std::string var_name = "sst";
  nc_type var_type = NC_FLOAT;
  std::string units = "degC";
  std::string standard_name;
  std::optional<double> scale_factor, add_offset, fill_value, missing_value;
  std::optional<std::pair<double, double>> valid_range;
  // Value in the file's units (before packing) at (time index, lat index, lon index); NaN = fill.
  std::function<double(std::size_t, std::size_t, std::size_t)> value = [](std::size_t, std::size_t, std::size_t) {
    return 25.0;
  };
};

void write_synthetic_sst(const SyntheticSst& spec);

// A fresh empty directory under the system temp dir, removed by the destructor.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

std::vector<double> linspace(double first, double step, std::size_t count);
void write_text(const std::string& path, const std::string& text);

}  // namespace otec::test
