#pragma once
// The SST cells of one region box over selected time steps, in the order samples are made:
// latitude ascending, longitude eastward from the box's western edge, whatever the file order.
#include <vector>

#include "core/sst/cf_time.hpp"
#include "core/sst/regime_config.hpp"
#include "core/sst/sst_catalog.hpp"

namespace otec {

struct BoxField {
  std::vector<double> lat;          // ascending, degrees north
  std::vector<double> lon;          // eastward, in the convention of the box's west edge
  std::vector<CalendarDate> dates;  // one per selected time step
  std::vector<float> values;        // [time][lat][lon], °C, NaN where masked

  std::size_t n_lat() const { return lat.size(); }
  std::size_t n_lon() const { return lon.size(); }
  float at(std::size_t t, std::size_t i, std::size_t j) const { return values[(t * lat.size() + i) * lon.size() + j]; }
};

// Indices into catalog.steps of the steps a regime selects (months, then time_range).
std::vector<std::size_t> select_time_steps(const SstCatalog& catalog, const RegimeConfig& regime);

// Reads, unpacks, masks and converts to °C the cells of `region` at the given steps.
BoxField read_box(const SstCatalog& catalog, const RegionConfig& region, const std::vector<std::size_t>& steps);

}  // namespace otec
