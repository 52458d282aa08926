#pragma once
// The cold water under the SST cells (docs/plant.md): for every cell of a regime's SST box, that
// month's deep-water temperature at the nearest cell of the deep-water grid (a monthly
// climatology such as the World Ocean Atlas, read at data.cold_water.depth).
#include <vector>

#include "core/sst/box_field.hpp"
#include "core/sst/sst_catalog.hpp"

namespace otec {

// [time][lat][lon] like box.values, °C; NaN where the nearest deep cell has no water at the
// depth or lies farther than one deep grid spacing. Throws InputError when the deep data have
// no time step in a month the box needs.
std::vector<float> deep_water_cells(const SstCatalog& deep, const BoxField& box, const RegionConfig& region);

}  // namespace otec
