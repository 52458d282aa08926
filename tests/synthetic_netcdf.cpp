#include "tests/synthetic_netcdf.hpp"

#include <catch2/catch.hpp>
#include <fstream>
#include <random>

namespace otec::test {
namespace {

void ok(int status) {
  if (status != NC_NOERR) FAIL("netCDF: " << nc_strerror(status));
}

void put_text(int ncid, int varid, const char* name, const std::string& value) {
  ok(nc_put_att_text(ncid, varid, name, value.size(), value.c_str()));
}

void put_number(int ncid, int varid, const char* name, nc_type type, double value) {
  ok(nc_put_att_double(ncid, varid, name, type, 1, &value));
}

int define_coordinate(int ncid, const std::string& name, std::size_t length, const std::string& units, int* dimid) {
  ok(nc_def_dim(ncid, name.c_str(), length, dimid));
  int varid = -1;
  ok(nc_def_var(ncid, name.c_str(), NC_DOUBLE, 1, dimid, &varid));
  if (!units.empty()) put_text(ncid, varid, "units", units);
  return varid;
}

}  // namespace

void write_synthetic_sst(const SyntheticSst& s) {
  int ncid = -1;
  ok(nc_create(s.path.c_str(), s.format, &ncid));
  int lat_dim = -1, lon_dim = -1, time_dim = -1, zlev_dim = -1;
  int time_var = -1;
  if (s.time_dimension) {
    time_var = define_coordinate(ncid, s.time_name, s.time.size(), s.time_units, &time_dim);
  } else {
    ok(nc_def_var(ncid, s.time_name.c_str(), NC_DOUBLE, 0, nullptr, &time_var));
    put_text(ncid, time_var, "units", s.time_units);
  }
  if (!s.calendar.empty()) put_text(ncid, time_var, "calendar", s.calendar);
  int zlev_var = -1;
  if (s.zlev) zlev_var = define_coordinate(ncid, "zlev", 1, "meters", &zlev_dim);
  int lat_var = -1;
  if (s.with_lat_coordinate) {
    lat_var = define_coordinate(ncid, s.lat_name, s.lat.size(), s.lat_units, &lat_dim);
  } else {
    ok(nc_def_dim(ncid, s.lat_name.c_str(), s.lat.size(), &lat_dim));
  }
  const int lon_var = define_coordinate(ncid, s.lon_name, s.lon.size(), s.lon_units, &lon_dim);

  std::vector<int> dims;
  if (s.time_dimension) dims.push_back(time_dim);
  if (s.zlev) dims.push_back(zlev_dim);
  if (s.lon_before_lat) {
    dims.push_back(lon_dim);
    dims.push_back(lat_dim);
  } else {
    dims.push_back(lat_dim);
    dims.push_back(lon_dim);
  }
  int var = -1;
  ok(nc_def_var(ncid, s.var_name.c_str(), s.var_type, static_cast<int>(dims.size()), dims.data(), &var));
  if (s.deflate) ok(nc_def_var_deflate(ncid, var, 1, 1, 4));
  if (s.fill_value) put_number(ncid, var, "_FillValue", s.var_type, *s.fill_value);
  if (s.missing_value) put_number(ncid, var, "missing_value", s.var_type, *s.missing_value);
  if (s.scale_factor) put_number(ncid, var, "scale_factor", NC_FLOAT, *s.scale_factor);
  if (s.add_offset) put_number(ncid, var, "add_offset", NC_FLOAT, *s.add_offset);
  if (s.valid_range) {
    const double range[2] = {s.valid_range->first, s.valid_range->second};
    ok(nc_put_att_double(ncid, var, "valid_range", s.var_type, 2, range));
  }
  if (!s.units.empty()) put_text(ncid, var, "units", s.units);
  if (!s.standard_name.empty()) put_text(ncid, var, "standard_name", s.standard_name);
  ok(nc_enddef(ncid));

  if (s.time_dimension) {
    ok(nc_put_var_double(ncid, time_var, s.time.data()));
  } else {
    ok(nc_put_var_double(ncid, time_var, s.time.data()));
  }
  if (zlev_var >= 0) {
    const double zero = 0.0;
    ok(nc_put_var_double(ncid, zlev_var, &zero));
  }
  if (lat_var >= 0) ok(nc_put_var_double(ncid, lat_var, s.lat.data()));
  ok(nc_put_var_double(ncid, lon_var, s.lon.data()));

  const std::size_t nt = s.time_dimension ? s.time.size() : 1;
  std::vector<double> data;
  const double scale = s.scale_factor.value_or(1.0), offset = s.add_offset.value_or(0.0);
  for (std::size_t t = 0; t < nt; ++t) {
    const std::size_t outer = s.lon_before_lat ? s.lon.size() : s.lat.size();
    const std::size_t inner = s.lon_before_lat ? s.lat.size() : s.lon.size();
    for (std::size_t a = 0; a < outer; ++a) {
      for (std::size_t b = 0; b < inner; ++b) {
        const std::size_t i = s.lon_before_lat ? b : a, j = s.lon_before_lat ? a : b;
        const double v = s.value(t, i, j);
        double raw = std::isnan(v) ? s.fill_value.value_or(NC_FILL_DOUBLE) : (v - offset) / scale;
        if (s.var_type != NC_FLOAT && s.var_type != NC_DOUBLE && !std::isnan(v)) raw = std::round(raw);
        data.push_back(raw);
      }
    }
  }
  ok(nc_put_var_double(ncid, var, data.data()));
  ok(nc_close(ncid));
}

TempDir::TempDir() {
  std::random_device rd;
  path_ = std::filesystem::temp_directory_path() / ("otec-test-" + std::to_string(rd()) + std::to_string(rd()));
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::permissions(path_, std::filesystem::perms::owner_all, std::filesystem::perm_options::add, ignored);
  std::filesystem::remove_all(path_, ignored);
}

std::vector<double> linspace(double first, double step, std::size_t count) {
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) out.push_back(first + step * static_cast<double>(i));
  return out;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

}  // namespace otec::test
