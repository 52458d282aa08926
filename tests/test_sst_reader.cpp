// The SST reader on files written in the layouts of real products.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>

#include "core/common/errors.hpp"
#include "core/sst/box_field.hpp"
#include "core/sst/sst_catalog.hpp"
#include "tests/synthetic_netcdf.hpp"

using namespace otec;
using otec::test::linspace;
using otec::test::SyntheticSst;
using otec::test::TempDir;

namespace {

RegionConfig box(double s, double n, double w, double e) { return {{s, n}, {w, e}}; }

std::vector<std::size_t> all_steps(const SstCatalog& c) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < c.steps.size(); ++i) out.push_back(i);
  return out;
}

}  // namespace

TEST_CASE("OSTIA-like: packed int16 Kelvin in compressed NetCDF-4, one file per day", "[sst][reader]") {
  TempDir dir;
  // File names sort opposite to their dates: the catalog must order by time.
  const std::vector<std::pair<std::string, double>> days = {{"c.nc", 0}, {"b.nc", 1}, {"a.nc", 2}};
  for (const auto& [name, day] : days) {
    SyntheticSst s;
    s.path = dir.file(name);
    s.format = NC_CLOBBER | NC_NETCDF4;
    s.deflate = true;
    s.var_name = "analysed_sst";
    s.standard_name = "sea_surface_foundation_temperature";
    s.var_type = NC_SHORT;
    s.units = "kelvin";
    s.scale_factor = 0.01;
    s.add_offset = 273.15;
    s.fill_value = -32768;
    s.lat = linspace(-0.975, 0.05, 40);
    s.lon = linspace(-179.975, 0.05, 30);
    s.time = {day * 86400.0};
    s.time_units = "seconds since 1981-01-01 00:00:00";
    const double d = day;
    s.value = [d](std::size_t, std::size_t i, std::size_t j) {
      if (i == 0 && j == 0) return std::nan("");  // land
      return 273.15 + 25.0 + 0.1 * static_cast<double>(i) + 0.01 * static_cast<double>(j) + d;
    };
    otec::test::write_synthetic_sst(s);
  }
  const SstCatalog catalog = open_sst_catalog({dir.path().string(), ""});
  REQUIRE(catalog.files.size() == 3);
  REQUIRE(catalog.steps.size() == 3);
  CHECK(catalog.files[0].layout.name == "analysed_sst");
  CHECK(catalog.steps[0].date == CalendarDate{1981, 1, 1});
  CHECK(catalog.steps[2].date == CalendarDate{1981, 1, 3});
  CHECK(catalog.files[catalog.steps[0].file].path == dir.file("c.nc"));

  const BoxField field = read_box(catalog, box(-1, 1, -180, 170), all_steps(catalog));
  REQUIRE(field.n_lat() == 40);
  REQUIRE(field.n_lon() == 30);
  CHECK(std::isnan(field.at(0, 0, 0)));
  // Packed to 0.01 K: the unpacked °C value is within the packing step.
  CHECK(field.at(0, 3, 4) == Approx(25.0 + 0.3 + 0.04).margin(0.006));
  CHECK(field.at(2, 3, 4) == Approx(27.0 + 0.3 + 0.04).margin(0.006));
}

TEST_CASE("COADS-like: float Deg C, missing_value, longitudes 21..379, upper-case names", "[sst][reader]") {
  TempDir dir;
  SyntheticSst s;
  s.path = dir.file("coads.cdf");
  s.lat_name = "COADSY";
  s.lon_name = "COADSX";
  s.time_name = "TIME";
  s.var_name = "SST";
  s.units = "Deg C";
  s.missing_value = -1e34;
  s.fill_value = -1e34;
  s.lat = linspace(-9, 2, 10);
  s.lon = linspace(21, 2, 180);
  s.time = {366, 1096.485};
  s.time_units = "hour since 0000-01-01 00:00:00";
  s.value = [&s](std::size_t t, std::size_t i, std::size_t j) {
    if (j == 179) return std::nan("");
    return 20.0 + static_cast<double>(t) + s.lon[j] / 1000.0 + static_cast<double>(i) / 100.0;
  };
  otec::test::write_synthetic_sst(s);
  const SstCatalog catalog = open_sst_catalog({s.path, ""});
  CHECK(catalog.steps[1].date == CalendarDate{0, 2, 15});

  SECTION("a box given in −180..180 matches COADS cells 251..279") {
    const BoxField f = read_box(catalog, box(-5, 5, -110, -80), all_steps(catalog));
    REQUIRE(f.n_lon() == 15);
    CHECK(f.lon.front() == Approx(-109));
    CHECK(f.lon.back() == Approx(-81));
    CHECK(f.at(0, 0, 0) == Approx(20.0 + 0.251 + 0.02).epsilon(1e-6));
    CHECK(f.lat.front() == Approx(-5));
    CHECK(f.n_lat() == 6);
  }
  SECTION("a box across the dateline, and the cell at 379 (= 19°E) masked by missing_value") {
    const BoxField f = read_box(catalog, box(-9, 9, 15, 25), all_steps(catalog));
    REQUIRE(f.n_lon() == 6);  // 15 17 19 21 23 25 in box terms
    CHECK(f.lon[2] == Approx(19));
    CHECK(std::isnan(f.at(0, 0, 2)));
    CHECK(f.at(0, 0, 3) == Approx(20.0 + 0.021).epsilon(1e-6));
    const BoxField g = read_box(catalog, box(-9, 9, 160, 200), all_steps(catalog));
    CHECK(g.n_lon() == 20);
    CHECK(g.lon.front() == Approx(161));
    CHECK(g.lon.back() == Approx(199));
  }
}

TEST_CASE("OISST-like: sst(time, zlev, lat, lon) with a singleton zlev", "[sst][reader]") {
  TempDir dir;
  SyntheticSst s;
  s.path = dir.file("oisst.nc");
  s.zlev = true;
  s.units = "Celsius";
  s.time_units = "days since 1800-01-01 00:00:00";
  s.time = {73048};
  s.lat = linspace(-1.875, 0.25, 16);
  s.lon = linspace(0.125, 0.25, 8);
  s.value = [](std::size_t, std::size_t i, std::size_t j) {
    return 10.0 * static_cast<double>(i) + static_cast<double>(j);
  };
  otec::test::write_synthetic_sst(s);
  const SstCatalog catalog = open_sst_catalog({s.path, ""});
  CHECK(catalog.steps[0].date == CalendarDate{2000, 1, 1});
  const BoxField f = read_box(catalog, box(-2, 2, 0, 2), all_steps(catalog));
  REQUIRE(f.n_lat() == 16);
  REQUIRE(f.n_lon() == 8);
  CHECK(f.at(0, 5, 7) == Approx(57.0));
}

TEST_CASE("descending latitude and lon-before-lat storage give the same samples order", "[sst][reader]") {
  TempDir dir;
  auto make = [&dir](const std::string& name, bool descending, bool lon_first) {
    SyntheticSst s;
    s.path = dir.file(name);
    s.lat = descending ? linspace(9, -2, 10) : linspace(-9, 2, 10);
    s.lon = linspace(100, 2, 5);
    s.time = {0};
    s.lon_before_lat = lon_first;
    const auto lat = s.lat, lon = s.lon;
    s.value = [lat, lon](std::size_t, std::size_t i, std::size_t j) { return lat[i] + lon[j] / 1000.0; };
    otec::test::write_synthetic_sst(s);
    const SstCatalog c = open_sst_catalog({s.path, ""});
    return read_box(c, box(-9, 9, 100, 108), all_steps(c));
  };
  const BoxField ascending = make("up.nc", false, false);
  const BoxField descending = make("down.nc", true, false);
  const BoxField transposed = make("lonlat.nc", true, true);
  CHECK(ascending.lat == descending.lat);
  CHECK(ascending.values == descending.values);
  CHECK(ascending.values == transposed.values);
  CHECK(ascending.at(0, 0, 1) == Approx(-9 + 0.102));
}

TEST_CASE("−180..180 longitudes: a [160, 200] box crosses the dateline eastward", "[sst][reader]") {
  TempDir dir;
  SyntheticSst s;
  s.path = dir.file("global.nc");
  s.lat = {0};
  s.lon = linspace(-175, 10, 36);  // -175 .. 175
  s.time = {0};
  const auto lon = s.lon;
  s.value = [lon](std::size_t, std::size_t, std::size_t j) { return lon[j]; };
  otec::test::write_synthetic_sst(s);
  const SstCatalog c = open_sst_catalog({s.path, ""});
  const BoxField f = read_box(c, box(0, 0, 160, 200), all_steps(c));
  REQUIRE(f.n_lon() == 4);
  CHECK(f.lon == std::vector<double>{165, 175, 185, 195});
  CHECK(f.values == std::vector<float>{165, 175, -175, -165});
}

TEST_CASE("noleap calendar and valid_range masking", "[sst][reader]") {
  TempDir dir;
  SyntheticSst s;
  s.path = dir.file("model.nc");
  s.calendar = "noleap";
  s.time_units = "days since 2000-01-01";
  s.time = {58, 59};
  s.lat = {0, 1};
  s.lon = {0, 1};
  s.valid_range = std::make_pair(-2.0, 40.0);
  s.value = [](std::size_t, std::size_t i, std::size_t j) { return i == 1 && j == 1 ? 99.0 : 20.0; };
  otec::test::write_synthetic_sst(s);
  const SstCatalog c = open_sst_catalog({s.path, ""});
  CHECK(c.steps[0].date == CalendarDate{2000, 2, 28});
  CHECK(c.steps[1].date == CalendarDate{2000, 3, 1});
  const BoxField f = read_box(c, box(0, 1, 0, 1), all_steps(c));
  CHECK(f.at(0, 0, 0) == 20.0f);
  CHECK(std::isnan(f.at(0, 1, 1)));
}

TEST_CASE("a field without a time dimension takes its date from a scalar time variable", "[sst][reader]") {
  TempDir dir;
  SyntheticSst s;
  s.path = dir.file("one.nc");
  s.time_dimension = false;
  s.time = {10};
  s.lat = {0, 1};
  s.lon = {0, 1};
  otec::test::write_synthetic_sst(s);
  const SstCatalog c = open_sst_catalog({s.path, ""});
  REQUIRE(c.steps.size() == 1);
  CHECK(c.steps[0].date == CalendarDate{2000, 1, 11});
}

TEST_CASE("reader errors name the file and what is wrong", "[sst][reader][errors]") {
  TempDir dir;
  SyntheticSst s;
  s.path = dir.file("ok.nc");
  s.lat = {0, 1};
  s.lon = {0, 1};
  s.time = {0};
  s.var_name = "temperature";
  otec::test::write_synthetic_sst(s);

  SECTION("missing file") {
    CHECK_THROWS_MATCHES(open_sst_catalog({dir.file("nope.nc"), ""}), InputError,
                         Catch::Message(dir.file("nope.nc") + ": no such file (data.sst.files)"));
  }
  SECTION("not NetCDF") {
    otec::test::write_text(dir.file("text.nc"), "this is not netcdf\n");
    CHECK_THROWS_WITH(open_sst_catalog({dir.file("text.nc"), ""}), Catch::Contains("cannot open as NetCDF"));
  }
  SECTION("truncated") {
    std::ifstream in(s.path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    otec::test::write_text(dir.file("cut.nc"), bytes.substr(0, bytes.size() / 2));
    CHECK_THROWS_AS(
        [&] {
          const SstCatalog c = open_sst_catalog({dir.file("cut.nc"), "temperature"});
          read_box(c, box(0, 1, 0, 1), {0});
        }(),
        InputError);
  }
  SECTION("variable absent: the candidates are listed") {
    CHECK_THROWS_WITH(open_sst_catalog({s.path, ""}),
                      Catch::Contains("no SST variable") && Catch::Contains("temperature"));
    CHECK_THROWS_WITH(open_sst_catalog({s.path, "analysed_sst"}),
                      Catch::Contains("no variable 'analysed_sst'") && Catch::Contains("candidates: temperature"));
  }
  SECTION("no latitude coordinate") {
    SyntheticSst t = s;
    t.path = dir.file("nolat.nc");
    t.var_name = "sst";
    t.with_lat_coordinate = false;
    otec::test::write_synthetic_sst(t);
    CHECK_THROWS_WITH(open_sst_catalog({t.path, ""}), Catch::Contains("no latitude coordinate"));
  }
  SECTION("a glob that matches nothing, an empty directory") {
    CHECK_THROWS_WITH(open_sst_catalog({dir.file("*.grib"), ""}), Catch::Contains("no file matches"));
    std::filesystem::create_directory(dir.path() / "empty");
    CHECK_THROWS_WITH(open_sst_catalog({dir.file("empty"), ""}), Catch::Contains("holds no *.nc"));
  }
  SECTION("units that are not a temperature") {
    SyntheticSst t = s;
    t.path = dir.file("f.nc");
    t.var_name = "sst";
    t.units = "degF";
    otec::test::write_synthetic_sst(t);
    CHECK_THROWS_WITH(open_sst_catalog({t.path, ""}), Catch::Contains("units 'degF'"));
  }
}
