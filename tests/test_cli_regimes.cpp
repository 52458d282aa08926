// `otec-crl regimes` end to end, as a user runs it.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "tests/cli_runner.hpp"
#include "tests/synthetic_netcdf.hpp"

using otec::test::expect_input_error;
using otec::test::run_cli;
using otec::test::TempDir;

namespace {

const std::string kPaper = std::string(OTEC_SOURCE_DIR) + "/configs/paper.yaml";

}  // namespace

TEST_CASE("regimes prints the Table III analogue and writes regimes.csv and the features", "[cli][regimes]") {
  TempDir dir;
  const auto r =
      run_cli("regimes " + kPaper + " --out " + dir.file("out") + " --features " + dir.file("f/features.csv"));
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("T1") != std::string::npos);
  CHECK(r.out.find("28.55") != std::string::npos);
  CHECK(r.out.find("23.57") != std::string::npos);
  CHECK(r.out.find("oracle eval") != std::string::npos);
  CHECK(r.out.find("0.5061") != std::string::npos);  // T1's eval-split oracle
  std::ifstream csv(dir.file("out/regimes.csv"));
  std::string header, first;
  std::getline(csv, header);
  std::getline(csv, first);
  CHECK(header ==
        "regime,description,n_train,n_eval,mu_sst,sigma_sst,min_sst,max_sst,dt_hat_mean,oracle_train,oracle_eval,"
        "random_eval");
  CHECK(first.rfind("T1,High-temperature stable (dry-season peak),2124,532,28.5", 0) == 0);
  std::ifstream features(dir.file("f/features.csv"));
  std::getline(features, header);
  CHECK(header == "regime,split,index,time,lat,lon,mean,std,min,max,z_mean,z_std,z_min,z_max,dt_hat");
  std::size_t rows = 0;
  for (std::string line; std::getline(features, line);) ++rows;
  CHECK(rows == 2656 + 972 + 156 + 624);
}

TEST_CASE("help and version flags exit with status 0", "[cli]") {
  auto r = run_cli("--help");
  CHECK(r.status == 0);
  CHECK(r.out.find("regimes") != std::string::npos);
  r = run_cli("regimes --help");
  CHECK(r.status == 0);
  CHECK(r.out.find("--features") != std::string::npos);
  r = run_cli("--version");
  CHECK(r.status == 0);
  CHECK(r.out.find("otec-crl ") == 0);
}

TEST_CASE("bad command lines and bad inputs: status 2, one line, no output written", "[cli][errors]") {
  TempDir dir;
  const std::string out = dir.file("out");
  SECTION("no command, unknown flag, missing config argument") {
    expect_input_error(run_cli(""), "subcommand");
    expect_input_error(run_cli("regimes " + kPaper + " --bogus"), "--bogus");
    expect_input_error(run_cli("regimes"), "config");
  }
  SECTION("missing config file") {
    expect_input_error(run_cli("regimes " + dir.file("nope.yaml") + " --out " + out), dir.file("nope.yaml"));
  }
  SECTION("unknown key, named with line:column and the closest key") {
    otec::test::write_text(dir.file("c.yaml"), "data: {sst: {files: x.nc}}\nfeatures: {standardise: none}\n");
    const auto r = run_cli("regimes " + dir.file("c.yaml") + " --out " + out);
    expect_input_error(r, dir.file("c.yaml") + ":2:12: features.standardise: unknown key");
    CHECK(r.err.find("did you mean 'standardize'") != std::string::npos);
  }
  SECTION("--set of an unknown key") {
    expect_input_error(run_cli("regimes " + kPaper + " --set split.train_fractoin=0.5"),
                       "did you mean 'train_fraction'");
  }
  SECTION("SST file missing, not NetCDF") {
    otec::test::write_text(dir.file("c.yaml"), "data: {sst: {files: " + dir.file("none.nc") + "}}\n");
    expect_input_error(run_cli("regimes " + dir.file("c.yaml") + " --out " + out),
                       dir.file("none.nc") + ": no such file");
    otec::test::write_text(dir.file("bad.nc"), "garbage");
    otec::test::write_text(dir.file("c.yaml"), "data: {sst: {files: " + dir.file("bad.nc") + "}}\n");
    expect_input_error(run_cli("regimes " + dir.file("c.yaml") + " --out " + out),
                       dir.file("bad.nc") + ": cannot open as NetCDF");
  }
  SECTION("a regime that selects no valid cell (all land)") {
    const auto r = run_cli("regimes " + kPaper + " --out " + out + " --set regimes.T2.region.lat=[40,44]" +
                           " --set regimes.T2.region.lon=[100,104]");
    expect_input_error(r, "regime T2: selects no valid SST cell");
  }
  CHECK_FALSE(std::filesystem::exists(out + "/regimes.csv"));
}
