// The closed-cycle plant through the commands: train writes plant.csv with the plant's own
// quantities, the classical controllers run it, eval reproduces the final rows, control names
// its controls, and the Python-facing names come from the plant table.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "core/common/format.hpp"
#include "core/experiment/method_table.hpp"
#include "tests/cli_runner.hpp"
#include "tests/committed_results.hpp"
#include "tests/synthetic_netcdf.hpp"

using otec::test::lines;
using otec::test::run_cli;
using otec::test::slurp;

namespace {
namespace fs = std::filesystem;
const std::string kSmoke = std::string(OTEC_SOURCE_DIR) + "/configs/smoke.yaml";
const std::string kClosedCycle = " --set env.plant=closed_cycle ";
}  // namespace

TEST_CASE("train on the closed-cycle plant writes its quantities, and eval and the controllers run it",
          "[cli][plant][closed_cycle]") {
  otec::test::TempDir dir;
  const std::string flags = kClosedCycle + "--seeds 1 --set experiment.timesteps_per_task=1024 ";
  const auto run = run_cli("-q train " + kSmoke + flags +
                           "--methods ppo,design_point,extremum_seeking,model_based --out " + dir.file("t"));
  INFO(run.err);
  REQUIRE(run.status == 0);
  const auto plant = lines(slurp(dir.path() / "t/plant.csv"));
  REQUIRE(!plant.empty());
  CHECK(plant.front() ==
        "method,lambda,seed,trained_through,task,net_kw,gross_kw,pumping_kw,ammonia_kg_s,oracle_net_kw");
  CHECK(plant.size() == 1 + 4 * 4 * 4);  // 4 methods × 1 seed × 4 tasks × 4 regimes
  const auto report = run_cli("-q report " + dir.file("t") + " --table plant").out;
  CHECK(report.find("closed-cycle plant") != std::string::npos);
  CHECK(report.find("ammonia kg/s") != std::string::npos);
  // eval of the final checkpoints gives train's final rows.
  REQUIRE(run_cli("-q eval --checkpoints " + dir.file("t/checkpoints") + " --out " + dir.file("ev")).status == 0);
  std::set<std::string> final_rows, evaluated;
  for (const auto& row : plant) {
    if (row.rfind("ppo,", 0) == 0 && row.find(",T4,T") != std::string::npos) final_rows.insert(row);
  }
  const auto ev = lines(slurp(dir.path() / "ev/plant.csv"));
  evaluated.insert(ev.begin() + 1, ev.end());
  CHECK(evaluated == final_rows);
  // control names the plant's controls and quantities.
  const std::string input = dir.file("measured.csv");
  {
    std::ofstream in(input);
    in << "time,warm_c,cold_c\n2020-01,27.5,4.6\n2020-02,26.0,4.8\n";
  }
  const auto control =
      run_cli("-q control --checkpoint " + dir.file("t/checkpoints/ppo_l0_s1/after_T4.nc") + " --input " + input);
  INFO(control.err);
  REQUIRE(control.status == 0);
  CHECK(lines(control.out).front() ==
        "row,time,status,warm_flow,cold_flow,evaporator_pressure,net_kw,gross_kw,pumping_kw,ammonia_kg_s,"
        "ammonia_pump_kw,evaporator_kw,warm_flow_m3s,cold_flow_m3s,evaporating_temperature_c,"
        "condensing_temperature_c,evaporator_pressure_kpa,condenser_pressure_kpa,reward,reason");
}

TEST_CASE("every method, reference and controller trains on the closed-cycle plant and evaluates from checkpoints",
          "[cli][plant][closed_cycle]") {
  otec::test::TempDir dir;
  std::vector<std::string> methods;
  for (const otec::MethodInfo& m : otec::known_methods()) methods.push_back(m.name);
  const std::string flags =
      kClosedCycle + "--seeds 1 --set experiment.timesteps_per_task=512 --set network.hidden=[16] ";
  const auto run =
      run_cli("-q train " + kSmoke + flags + "--methods " + otec::join(methods, ",") + " --out " + dir.file("all"));
  INFO(run.err);
  REQUIRE(run.status == 0);
  const std::string runs = slurp(dir.path() / "all/runs.csv");
  for (const std::string& m : methods) {
    INFO(m);
    CHECK(runs.find(m + ",") != std::string::npos);
  }
  CHECK(runs.find(",failed,") == std::string::npos);
  const auto ev = run_cli("-q eval --checkpoints " + dir.file("all/checkpoints") + " --all --out " + dir.file("ev"));
  INFO(ev.err);
  CHECK(ev.status == 0);
  CHECK(lines(slurp(dir.path() / "ev/plant.csv")).size() > 1);
}

TEST_CASE("a closed-cycle key out of range is a one-line status-2 error naming it", "[cli][plant][closed_cycle]") {
  otec::test::expect_input_error(run_cli("-q regimes " + kSmoke + kClosedCycle + "--set closed_cycle.pinch=-1"),
                                 "closed_cycle.pinch");
}

TEST_CASE("configs/closed_cycle.yaml reproduces the committed results/closed_cycle byte for byte",
          "[long][cli][plant][closed_cycle]") {
  otec::test::TempDir dir;
  const std::string config = std::string(OTEC_SOURCE_DIR) + "/configs/closed_cycle.yaml";
  const fs::path committed = std::string(OTEC_SOURCE_DIR) + "/results/closed_cycle";
  REQUIRE(run_cli("-q train " + config + " --out " + dir.file("cc")).status == 0);
  std::vector<std::string> files(std::begin(otec::test::kResultFiles), std::end(otec::test::kResultFiles));
  files.emplace_back("plant.csv");
  files.emplace_back("train_stats.csv");
  otec::test::check_against_committed(dir.path() / "cc", committed, files,
                                      "regenerate with scripts/reproduce_closed_cycle.sh");
}

TEST_CASE("one run of configs/closed_cycle.yaml reproduces its rows of the committed results/closed_cycle",
          "[paper][cli][plant][closed_cycle]") {
  otec::test::TempDir dir;
  const std::string config = std::string(OTEC_SOURCE_DIR) + "/configs/closed_cycle.yaml";
  const fs::path committed = std::string(OTEC_SOURCE_DIR) + "/results/closed_cycle";
  REQUIRE(run_cli("-q train " + config + " --methods ppo --seeds 42 --out " + dir.file("cc")).status == 0);
  for (const char* file : {"rewards.csv", "plant.csv", "learning_curves.csv", "train_stats.csv"}) {
    const std::vector<std::string> theirs = otec::test::run_rows(lines(slurp(committed / file)), "ppo,0,42,");
    otec::test::check_rows_against_committed(
        lines(slurp(dir.path() / "cc" / file)), theirs,
        (committed / file).string() + " (regenerate with scripts/reproduce_closed_cycle.sh if a change is intended)");
  }
}
