#include "core/sst/box_field.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>

#include "core/common/errors.hpp"
#include "core/common/format.hpp"
#include "core/sst/netcdf_file.hpp"

namespace otec {
namespace {

constexpr double kCoordinateTolerance = 1e-6;

struct AxisSelection {
  std::vector<std::size_t> indices;  // storage indices in sample order
  std::vector<double> coordinates;   // coordinate of each, in sample order
};

AxisSelection select_latitudes(const std::vector<double>& lat, double south, double north) {
  AxisSelection out;
  std::vector<std::size_t> order(lat.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&lat](std::size_t a, std::size_t b) { return lat[a] < lat[b]; });
  for (std::size_t i : order) {
    if (lat[i] >= south - kCoordinateTolerance && lat[i] <= north + kCoordinateTolerance) {
      out.indices.push_back(i);
      out.coordinates.push_back(lat[i]);
    }
  }
  return out;
}

// Longitudes match modulo 360: a cell belongs to [west, east] when its eastward offset from
// west is at most the box width, whatever convention (−180..180, 0..360, 21..379) the file uses.
AxisSelection select_longitudes(const std::vector<double>& lon, double west, double east) {
  const double width = east - west;
  std::vector<std::pair<double, std::size_t>> by_offset;
  for (std::size_t j = 0; j < lon.size(); ++j) {
    double offset = std::fmod(lon[j] - west, 360.0);
    if (offset < 0) offset += 360.0;
    if (offset > 360.0 - kCoordinateTolerance) offset = 0.0;
    if (offset <= width + kCoordinateTolerance) by_offset.emplace_back(offset, j);
  }
  std::stable_sort(by_offset.begin(), by_offset.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  AxisSelection out;
  for (std::size_t k = 0; k < by_offset.size(); ++k) {
    // A file that repeats its cyclic column (0 and 360) would list one cell twice.
    if (k > 0 && std::abs(by_offset[k].first - by_offset[k - 1].first) < kCoordinateTolerance) continue;
    out.indices.push_back(by_offset[k].second);
    out.coordinates.push_back(west + by_offset[k].first);
  }
  return out;
}

bool is_missing(double raw, const SstVariableLayout& layout) {
  if (std::isnan(raw)) return true;
  for (double m : layout.missing_raw) {
    if (raw == m || std::abs(raw - m) <= 1e-6 * std::abs(m)) return true;
  }
  const double compared = layout.valid_range_packed ? raw : raw * layout.scale_factor + layout.add_offset;
  return compared < layout.valid_min || compared > layout.valid_max;
}

}  // namespace

std::vector<std::size_t> select_time_steps(const SstCatalog& catalog, const RegimeConfig& regime) {
  std::vector<std::size_t> out;
  const bool has_range = regime.time_range.size() == 2;
  const CalendarDate first = has_range ? parse_iso_date(regime.time_range[0]) : CalendarDate{};
  const CalendarDate last = has_range ? parse_iso_date(regime.time_range[1]) : CalendarDate{};
  for (std::size_t s = 0; s < catalog.steps.size(); ++s) {
    const CalendarDate& date = catalog.steps[s].date;
    if (std::find(regime.months.begin(), regime.months.end(), date.month) == regime.months.end()) continue;
    if (has_range && (date < first || last < date)) continue;
    out.push_back(s);
  }
  return out;
}

BoxField read_box(const SstCatalog& catalog, const RegionConfig& region, const std::vector<std::size_t>& steps) {
  const AxisSelection lats = select_latitudes(catalog.lat, region.lat[0], region.lat[1]);
  const AxisSelection lons = select_longitudes(catalog.lon, region.lon[0], region.lon[1]);
  BoxField box;
  box.lat = lats.coordinates;
  box.lon = lons.coordinates;
  if (lats.indices.empty() || lons.indices.empty()) return box;

  const auto [imin, imax] = std::minmax_element(lats.indices.begin(), lats.indices.end());
  const auto [jmin, jmax] = std::minmax_element(lons.indices.begin(), lons.indices.end());
  const std::size_t rows = *imax - *imin + 1;
  const std::size_t cols = *jmax - *jmin + 1;
  // 2^28 values (2 GiB) per regime box; more is a misconfigured region or a corrupt file.
  constexpr double kMaxBoxValues = 268'435'456.0;
  const double cells = static_cast<double>(steps.size()) * static_cast<double>(rows) * static_cast<double>(cols);
  if (cells > kMaxBoxValues) {
    throw InputError("the region lat [" + format_double(region.lat[0]) + ", " + format_double(region.lat[1]) +
                     "], lon [" + format_double(region.lon[0]) + ", " + format_double(region.lon[1]) + "] selects " +
                     std::to_string(static_cast<long long>(cells)) +
                     " cell-steps, more than 268 million: narrow the box or the months");
  }
  std::vector<double> slab, deeper;
  box.values.reserve(steps.size() * lats.indices.size() * lons.indices.size());

  std::unique_ptr<NcFile> open_file;
  std::size_t open_index = static_cast<std::size_t>(-1);
  int varid = -1;
  for (std::size_t s : steps) {
    const SstTimeStep& step = catalog.steps[s];
    const SstFile& file = catalog.files[step.file];
    const SstVariableLayout& layout = file.layout;
    if (step.file != open_index) {
      open_file = std::make_unique<NcFile>(file.path);
      varid = *open_file->find_variable(layout.name);
      open_index = step.file;
    }
    const std::size_t ndims = layout.dim_lengths.size();
    std::vector<std::size_t> start(ndims, 0), count(ndims, 1);
    start[static_cast<std::size_t>(layout.lat_dim)] = *imin;
    count[static_cast<std::size_t>(layout.lat_dim)] = rows;
    start[static_cast<std::size_t>(layout.lon_dim)] = *jmin;
    count[static_cast<std::size_t>(layout.lon_dim)] = cols;
    if (layout.time_dim >= 0) start[static_cast<std::size_t>(layout.time_dim)] = step.index;
    slab.resize(rows * cols);
    const bool interpolated = layout.depth_dim >= 0 && layout.depth_weight > 0.0;
    if (layout.depth_dim >= 0) start[static_cast<std::size_t>(layout.depth_dim)] = layout.depth_upper;
    open_file->read_slab(varid, start, count, slab.data());
    if (interpolated) {
      start[static_cast<std::size_t>(layout.depth_dim)] = layout.depth_lower;
      deeper.resize(rows * cols);
      open_file->read_slab(varid, start, count, deeper.data());
    }
    // Row-major over the variable's own dimension order: lat may come after lon.
    const bool lat_first = layout.lat_dim < layout.lon_dim;
    const std::size_t lat_stride = lat_first ? cols : 1;
    const std::size_t lon_stride = lat_first ? 1 : rows;
    for (std::size_t i : lats.indices) {
      for (std::size_t j : lons.indices) {
        const std::size_t at = (i - *imin) * lat_stride + (j - *jmin) * lon_stride;
        const auto unpack = [&layout](double raw) {
          return is_missing(raw, layout) ? std::nan("")
                                         : raw * layout.scale_factor + layout.add_offset + layout.celsius_offset;
        };
        double value = unpack(slab[at]);
        // Linear in depth between the levels around it; missing if either is (the sea floor).
        if (interpolated) value += layout.depth_weight * (unpack(deeper[at]) - value);
        box.values.push_back(static_cast<float>(value));
      }
    }
    box.dates.push_back(step.date);
  }
  return box;
}

}  // namespace otec
