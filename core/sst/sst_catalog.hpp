#pragma once
// What the SST files hold, read once: the files in time order, the variable, its grid and
// every time step's date. Field values are read later, box by box (box_reader.hpp).
#include <string>
#include <vector>

#include "core/sst/cf_time.hpp"
#include "core/sst/sst_config.hpp"

namespace otec {

// How one file stores the SST variable: which dimension is which, and how to unpack it.
struct SstVariableLayout {
  std::string name;
  std::vector<std::size_t> dim_lengths;
  int lat_dim = -1, lon_dim = -1, time_dim = -1;  // positions in the variable's dimensions
  double scale_factor = 1.0, add_offset = 0.0;
  std::vector<double> missing_raw;               // _FillValue and missing_value, packed
  double valid_min = -1e300, valid_max = 1e300;  // in the units they are compared in
  bool valid_range_packed = true;                // CF: packed when typed like the data
  double celsius_offset = 0.0;                   // -273.15 for Kelvin data
};

struct SstFile {
  std::string path;
  SstVariableLayout layout;
  std::vector<CalendarDate> dates;  // one per time index in the file
};

struct SstTimeStep {
  std::size_t file;   // index into SstCatalog::files
  std::size_t index;  // time index inside that file
  CalendarDate date;
};

struct SstCatalog {
  std::vector<SstFile> files;
  std::vector<double> lat;         // as stored (ascending or descending)
  std::vector<double> lon;         // as stored (any convention, e.g. 21..379)
  std::vector<SstTimeStep> steps;  // ordered by date, then file name
};

// Expands `files` (path, glob or directory) to the file list, sorted by name.
std::vector<std::string> expand_sst_files(const std::string& files);

// Opens every file, finds the variable and coordinates, decodes time. Throws InputError.
SstCatalog open_sst_catalog(const SstSourceConfig& config);

}  // namespace otec
