#pragma once
// A bounds check of a NetCDF classic header (CDF-1, CDF-2, CDF-5) before netCDF-C parses it.
// The library allocates whatever counts a header claims before it finds the file too short,
// so a corrupt or hostile file of a few bytes can make it allocate and clear gigabytes. Here
// every count must fit in the bytes the file has; NetCDF-4 (HDF5) files are left to the library.
#include <string>

namespace otec {

// Throws InputError naming the file and the first count that cannot be right. Files that do
// not start with "CDF" pass untouched.
void check_classic_header(const std::string& path);

}  // namespace otec
