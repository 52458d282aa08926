#include "core/sst/deep_water.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/errors.hpp"

namespace otec {
namespace {

// The largest step between neighbouring values of an axis (its coarsest spacing).
double spacing(std::vector<double> axis) {
  std::sort(axis.begin(), axis.end());
  double widest = 0.0;
  for (std::size_t i = 1; i < axis.size(); ++i) widest = std::max(widest, axis[i] - axis[i - 1]);
  return widest;
}

// Eastward distance modulo 360, in [−180, 180).
double longitude_offset(double a, double b) {
  double d = std::fmod(a - b, 360.0);
  if (d < -180.0) d += 360.0;
  if (d >= 180.0) d -= 360.0;
  return d;
}

// Index of the nearest coordinate and its distance.
std::pair<std::size_t, double> nearest(const std::vector<double>& axis, double x, bool cyclic) {
  std::size_t best = 0;
  double distance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < axis.size(); ++k) {
    const double d = std::abs(cyclic ? longitude_offset(axis[k], x) : axis[k] - x);
    if (d < distance) best = k, distance = d;
  }
  return {best, distance};
}

}  // namespace

std::vector<float> deep_water_cells(const SstCatalog& deep, const BoxField& box, const RegionConfig& region) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<float> cells(box.values.size(), static_cast<float>(nan));
  if (box.values.empty()) return cells;
  // The deep box around the SST box, one deep cell wider on every side, so that every SST cell's
  // nearest deep cell is in it.
  const double dlat = spacing(deep.lat), dlon = spacing(deep.lon);
  RegionConfig wider = region;
  wider.lat = {std::max(region.lat[0] - dlat, -90.0), std::min(region.lat[1] + dlat, 90.0)};
  wider.lon = {region.lon[0] - dlon, region.lon[1] + dlon};
  if (wider.lon[1] - wider.lon[0] >= 360.0) wider.lon = {region.lon[0], region.lon[0] + 360.0 - 1e-9};
  // One deep time step per month the SST box has: the first of that month (a climatology has one).
  std::vector<std::size_t> steps, month_row(13, static_cast<std::size_t>(-1));
  for (const CalendarDate& date : box.dates) {
    if (month_row[static_cast<std::size_t>(date.month)] != static_cast<std::size_t>(-1)) continue;
    const auto it = std::find_if(deep.steps.begin(), deep.steps.end(),
                                 [&](const SstTimeStep& s) { return s.date.month == date.month; });
    if (it == deep.steps.end()) {
      throw InputError(deep.files.front().path + ": data.cold_water: no time step in month " +
                       std::to_string(date.month) + ", which the SST data have (a monthly climatology is expected)");
    }
    month_row[static_cast<std::size_t>(date.month)] = steps.size();
    steps.push_back(static_cast<std::size_t>(it - deep.steps.begin()));
  }
  const BoxField field = read_box(deep, wider, steps);
  if (field.lat.empty() || field.lon.empty()) return cells;
  for (std::size_t i = 0; i < box.n_lat(); ++i) {
    const auto [di, lat_distance] = nearest(field.lat, box.lat[i], false);
    for (std::size_t j = 0; j < box.n_lon(); ++j) {
      const auto [dj, lon_distance] = nearest(field.lon, box.lon[j], true);
      if (lat_distance > dlat || lon_distance > dlon) continue;
      for (std::size_t t = 0; t < box.dates.size(); ++t) {
        const std::size_t row = month_row[static_cast<std::size_t>(box.dates[t].month)];
        cells[(t * box.n_lat() + i) * box.n_lon() + j] = field.at(row, di, dj);
      }
    }
  }
  return cells;
}

}  // namespace otec
