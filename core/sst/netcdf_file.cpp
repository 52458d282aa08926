#include "core/sst/netcdf_file.hpp"

#include <filesystem>

#include "core/common/errors.hpp"
#include "core/sst/classic_header.hpp"

namespace otec {

NcFile::NcFile(const std::string& path) : path_(path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": no such file");
  check_classic_header(path);
  const int status = nc_open(path.c_str(), NC_NOWRITE, &ncid_);
  if (status != NC_NOERR) {
    ncid_ = -1;
    throw InputError(path + ": cannot open as NetCDF (" + nc_strerror(status) + ")");
  }
}

NcFile::~NcFile() {
  if (ncid_ >= 0) nc_close(ncid_);
}

void NcFile::check(int status, const std::string& what) const {
  if (status != NC_NOERR) throw InputError(path_ + ": " + what + ": " + nc_strerror(status));
}

std::vector<std::string> NcFile::variable_names() const {
  int count = 0;
  check(nc_inq_nvars(ncid_, &count), "listing variables");
  std::vector<std::string> names;
  names.reserve(static_cast<std::size_t>(count));
  for (int v = 0; v < count; ++v) names.push_back(variable_name(v));
  return names;
}

std::optional<int> NcFile::find_variable(const std::string& name) const {
  int varid = -1;
  if (nc_inq_varid(ncid_, name.c_str(), &varid) != NC_NOERR) return std::nullopt;
  return varid;
}

std::string NcFile::variable_name(int varid) const {
  char name[NC_MAX_NAME + 1] = {};
  check(nc_inq_varname(ncid_, varid, name), "reading a variable name");
  return name;
}

std::vector<NcDimension> NcFile::variable_dimensions(int varid) const {
  int ndims = 0;
  check(nc_inq_varndims(ncid_, varid, &ndims), "reading dimensions of " + variable_name(varid));
  std::vector<int> ids(static_cast<std::size_t>(ndims));
  if (ndims > 0) check(nc_inq_vardimid(ncid_, varid, ids.data()), "reading dimensions of " + variable_name(varid));
  std::vector<NcDimension> dims;
  for (int id : ids) {
    char name[NC_MAX_NAME + 1] = {};
    std::size_t length = 0;
    check(nc_inq_dim(ncid_, id, name, &length), "reading a dimension");
    dims.push_back({id, name, length});
  }
  return dims;
}

nc_type NcFile::variable_type(int varid) const {
  nc_type type = NC_NAT;
  check(nc_inq_vartype(ncid_, varid, &type), "reading the type of " + variable_name(varid));
  return type;
}

std::optional<std::string> NcFile::text_attribute(int varid, const std::string& name) const {
  nc_type type = NC_NAT;
  std::size_t length = 0;
  if (nc_inq_att(ncid_, varid, name.c_str(), &type, &length) != NC_NOERR) return std::nullopt;
  if (type == NC_CHAR) {
    std::string value(length, '\0');
    if (length > 0) check(nc_get_att_text(ncid_, varid, name.c_str(), value.data()), "reading attribute " + name);
    while (!value.empty() && (value.back() == '\0' || value.back() == ' ')) value.pop_back();
    return value;
  }
  if (type == NC_STRING && length == 1) {
    char* text = nullptr;
    check(nc_get_att_string(ncid_, varid, name.c_str(), &text), "reading attribute " + name);
    std::string value = text ? text : "";
    nc_free_string(1, &text);
    return value;
  }
  return std::nullopt;
}

std::optional<std::vector<double>> NcFile::numeric_attribute(int varid, const std::string& name,
                                                             nc_type* stored_type) const {
  nc_type type = NC_NAT;
  std::size_t length = 0;
  if (nc_inq_att(ncid_, varid, name.c_str(), &type, &length) != NC_NOERR) return std::nullopt;
  if (type == NC_CHAR || type == NC_STRING || length == 0) return std::nullopt;
  std::vector<double> values(length);
  check(nc_get_att_double(ncid_, varid, name.c_str(), values.data()), "reading attribute " + name);
  if (stored_type) *stored_type = type;
  return values;
}

std::vector<double> NcFile::read_all_doubles(int varid, std::size_t max_values) const {
  std::size_t total = 1;
  for (const auto& d : variable_dimensions(varid)) {
    if (d.length != 0 && total > max_values / d.length) {
      throw InputError(path_ + ": variable " + variable_name(varid) + " has more than " + std::to_string(max_values) +
                       " values, more than this reader accepts (corrupt file?)");
    }
    total *= d.length;
  }
  std::vector<double> values(total);
  if (total > 0) check(nc_get_var_double(ncid_, varid, values.data()), "reading variable " + variable_name(varid));
  return values;
}

void NcFile::read_slab(int varid, const std::vector<std::size_t>& start, const std::vector<std::size_t>& count,
                       double* out) const {
  check(nc_get_vara_double(ncid_, varid, start.data(), count.data(), out), "reading variable " + variable_name(varid));
}

}  // namespace otec
