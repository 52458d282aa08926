#pragma once
// Small RAII layer over the netCDF-C API: one open file, its variables and attributes.
// Every failure becomes an InputError naming the file (and variable where there is one).
#include <netcdf.h>

#include <optional>
#include <string>
#include <vector>

namespace otec {

struct NcDimension {
  int id;
  std::string name;
  std::size_t length;
};

class NcFile {
 public:
  explicit NcFile(const std::string& path);
  ~NcFile();
  NcFile(const NcFile&) = delete;
  NcFile& operator=(const NcFile&) = delete;

  const std::string& path() const { return path_; }
  int id() const { return ncid_; }

  std::vector<std::string> variable_names() const;
  std::optional<int> find_variable(const std::string& name) const;
  std::vector<NcDimension> variable_dimensions(int varid) const;
  nc_type variable_type(int varid) const;
  std::string variable_name(int varid) const;

  std::optional<std::string> text_attribute(int varid, const std::string& name) const;
  // Numeric attribute converted to double (netCDF converts), with its stored type.
  std::optional<std::vector<double>> numeric_attribute(int varid, const std::string& name,
                                                       nc_type* stored_type = nullptr) const;

  // The whole variable; throws InputError if it holds more than `max_values` (a guard against
  // corrupt files that declare absurd sizes).
  std::vector<double> read_all_doubles(int varid, std::size_t max_values = std::size_t{1} << 28) const;
  // Reads a hyperslab (start/count per dimension of the variable) as double.
  void read_slab(int varid, const std::vector<std::size_t>& start, const std::vector<std::size_t>& count,
                 double* out) const;

  // Throws InputError "<path>: <what>: <netCDF message>" when status is not NC_NOERR.
  void check(int status, const std::string& what) const;

 private:
  std::string path_;
  int ncid_ = -1;
};

}  // namespace otec
