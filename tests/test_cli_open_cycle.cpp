// The open-cycle plant from the command line: regimes with the deep water and the oracle's
// kW, plant.csv from train, eval and merge, interrupt → --resume to the same bytes, bad
// plant and cold-water keys as one-line errors.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <set>

#include "core/common/csv_reader.hpp"
#include "core/common/format.hpp"
#include "core/experiment/checkpoint.hpp"
#include "tests/cli_runner.hpp"
#include "tests/committed_results.hpp"
#include "tests/synthetic_netcdf.hpp"

using otec::test::lines;
using otec::test::run_cli;
using otec::test::run_shell;
using otec::test::slurp;
using otec::test::TempDir;

namespace {

namespace fs = std::filesystem;
const std::string kSmoke = std::string(OTEC_SOURCE_DIR) + "/configs/smoke.yaml";
const std::string kOpenCycle = " --set env.plant=open_cycle ";

}  // namespace

TEST_CASE("regimes on the open-cycle plant: deep water from the World Ocean Atlas and the oracle's kW",
          "[cli][plant]") {
  TempDir dir;
  const auto r = run_cli("regimes " + kSmoke + kOpenCycle + "--out " + dir.file("reg"));
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("T_c °C") != std::string::npos);
  CHECK(r.out.find("oracle kW") != std::string::npos);
  CHECK(r.err.find("deep water at 600 m: 1 file(s), variable TEMP") != std::string::npos);
  const auto rows = lines(slurp(dir.path() / "reg/regimes.csv"));
  CHECK(rows.front().find(",windows_no_deep_water,t_cold_mean,delta_t_mean,oracle_net_kw") != std::string::npos);
  // The paper's plant keeps its columns.
  const auto paper = run_cli("-q regimes " + kSmoke + " --out " + dir.file("paper"));
  REQUIRE(paper.status == 0);
  CHECK(lines(slurp(dir.path() / "paper/regimes.csv")).front() ==
        "regime,description,n_train,n_eval,mu_sst,sigma_sst,min_sst,max_sst,dt_hat_mean,oracle_train,oracle_eval,"
        "random_eval");
}

TEST_CASE("train on the open-cycle plant writes plant.csv, and eval, merge and --resume reproduce it", "[cli][plant]") {
  TempDir dir;
  const std::string flags = kOpenCycle + "--seeds 1,2 --set experiment.timesteps_per_task=1024 ";
  const auto whole = run_cli("-q train " + kSmoke + flags + "--out " + dir.file("whole"));
  INFO(whole.err);
  REQUIRE(whole.status == 0);
  const auto plant = lines(slurp(dir.path() / "whole/plant.csv"));
  REQUIRE(!plant.empty());
  CHECK(plant.front() ==
        "method,lambda,seed,trained_through,task,net_kw,gross_kw,pumping_kw,fresh_water_m3_per_day,oracle_net_kw");
  CHECK(plant.size() == 1 + 4 * 4 * 4);  // (PPO, PPO+EWC) × 2 seeds × 4 tasks × 4 regimes
  CHECK(fs::exists(dir.path() / "whole/plant.csv"));
  CHECK(run_cli("-q report " + dir.file("whole") + " --table plant").out.find("| PPO | T1 |") != std::string::npos);

  SECTION("merge of two shards gives the same plant.csv") {
    REQUIRE(run_cli("-q train " + kSmoke + flags + "--shard 1/2 --out " + dir.file("s1")).status == 0);
    REQUIRE(run_cli("-q train " + kSmoke + flags + "--shard 2/2 --out " + dir.file("s2")).status == 0);
    REQUIRE(run_cli("-q merge " + dir.file("m") + " " + dir.file("s1") + " " + dir.file("s2")).status == 0);
    for (const char* file : {"plant.csv", "rewards.csv", "regimes.csv", "summary.csv"}) {
      INFO(file);
      CHECK(slurp(dir.path() / "m" / file) == slurp(dir.path() / "whole" / file));
    }
  }
  SECTION("eval of the final checkpoints reproduces the final rows of plant.csv") {
    REQUIRE(run_cli("-q eval --checkpoints " + dir.file("whole/checkpoints") + " --out " + dir.file("ev")).status == 0);
    std::set<std::string> final_rows, evaluated;
    for (const auto& row : plant) {
      if (row.find(",T4,T") != std::string::npos) final_rows.insert(row);  // trained through T4
    }
    const auto ev = lines(slurp(dir.path() / "ev/plant.csv"));
    evaluated.insert(ev.begin() + 1, ev.end());
    CHECK(evaluated == final_rows);
  }
  SECTION("interrupted after the first task and resumed: the same bytes") {
    const std::string slow = flags + "--set experiment.timesteps_per_task=12000 --set network.hidden=[32,32] ";
    REQUIRE(run_cli("-q train " + kSmoke + slow + "--out " + dir.file("ref")).status == 0);
    const std::string cut = dir.file("cut");
    const auto first = otec::test::interrupt_when("-q train " + kSmoke + slow + "--out " + cut,
                                                  cut + "/.checkpoints.partial/ppo_l0_s1/after_T1.nc", "INT");
    REQUIRE(first.status == 130);
    const auto last = run_cli("-q train " + kSmoke + slow + "--out " + cut + " --resume");
    INFO(last.err);
    REQUIRE(last.status == 0);
    for (const char* file : {"plant.csv", "rewards.csv", "learning_curves.csv", "summary.csv"}) {
      INFO(file);
      CHECK(slurp(fs::path(cut) / file) == slurp(dir.path() / "ref" / file));
    }
  }
}

TEST_CASE("bad plant and cold-water values are one-line status-2 errors naming the key", "[cli][plant][config]") {
  TempDir dir;
  otec::test::expect_input_error(
      run_cli("-q train " + kSmoke + kOpenCycle + "--set plant.pump_efficiency=1.5 --out " + dir.file("a")),
      "plant.pump_efficiency: must be in (0, 1], got 1.5");
  otec::test::expect_input_error(
      run_cli("-q train " + kSmoke + kOpenCycle + "--set plant.cold_flow_max=0 --out " + dir.file("b")),
      "plant.cold_flow_max: must be > 0");
  otec::test::expect_input_error(
      run_cli("-q train " + kSmoke + kOpenCycle + "--set plant.cold_intake_depth=3000 --out " + dir.file("c")),
      "plant.cold_intake_depth: 3000 m is outside the depth axis");
  otec::test::expect_input_error(run_cli("-q regimes " + kSmoke + kOpenCycle + "--set data.cold_water.variable=SALT"),
                                 "data.cold_water.variable: no variable 'SALT'");
  CHECK_FALSE(fs::exists(dir.path() / "a"));
}

TEST_CASE("features.cold_water observes T_c as a fifth feature, and checkpoints record it", "[cli][plant][features]") {
  TempDir dir;
  const std::string flags = kOpenCycle + "--set features.cold_water=true --seeds 1 --methods ppo ";
  const auto r = run_cli("-q train " + kSmoke + flags + "--out " + dir.file("cf"));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto dump = run_shell("ncdump -h " + dir.file("cf/checkpoints/ppo_l0_s1/after_T4.nc"));
  CHECK(dump.out.find(":observation_size = 5") != std::string::npos);
  CHECK(dump.out.find("standardization_cold_mean(regime)") != std::string::npos);
  // The same run without the feature is another policy.
  REQUIRE(run_cli("-q train " + kSmoke + kOpenCycle + "--seeds 1 --methods ppo --out " + dir.file("four")).status == 0);
  CHECK(slurp(dir.path() / "cf/rewards.csv") != slurp(dir.path() / "four/rewards.csv"));
  // eval reads it back on its own config, and refuses a config that observes four features.
  const auto ev = run_cli("-q eval --checkpoints " + dir.file("cf/checkpoints") + " --out " + dir.file("ev"));
  INFO(ev.err);
  REQUIRE(ev.status == 0);
  otec::test::expect_input_error(run_cli("-q eval --checkpoints " + dir.file("cf/checkpoints") + " --config " + kSmoke +
                                         " --out " + dir.file("ev4")),
                                 "checkpoint observes 5 features, the config 4 (features.cold_water)");
}

TEST_CASE("configs/open_cycle.yaml reproduces the committed results/open_cycle byte for byte", "[long][cli][plant]") {
  TempDir dir;
  const std::string config = std::string(OTEC_SOURCE_DIR) + "/configs/open_cycle.yaml";
  const fs::path committed = std::string(OTEC_SOURCE_DIR) + "/results/open_cycle";
  REQUIRE(run_cli("-q train " + config + " --out " + dir.file("oc")).status == 0);
  std::vector<std::string> files(std::begin(otec::test::kResultFiles), std::end(otec::test::kResultFiles));
  files.emplace_back("plant.csv");
  files.emplace_back("train_stats.csv");
  otec::test::check_against_committed(dir.path() / "oc", committed, files,
                                      "regenerate with scripts/reproduce_open_cycle.sh");
}

TEST_CASE("one run of configs/open_cycle.yaml reproduces its rows of the committed results/open_cycle",
          "[paper][cli][plant]") {
  // The whole matrix is minutes of training (the `long` test above); one run's rows are the
  // same bytes, since runs are independent.
  TempDir dir;
  const std::string config = std::string(OTEC_SOURCE_DIR) + "/configs/open_cycle.yaml";
  const fs::path committed = std::string(OTEC_SOURCE_DIR) + "/results/open_cycle";
  REQUIRE(run_cli("-q train " + config + " --methods ppo --seeds 42 --out " + dir.file("oc")).status == 0);
  for (const char* file : {"rewards.csv", "plant.csv", "learning_curves.csv", "train_stats.csv"}) {
    const std::vector<std::string> theirs = otec::test::run_rows(lines(slurp(committed / file)), "ppo,0,42,");
    otec::test::check_rows_against_committed(
        lines(slurp(dir.path() / "oc" / file)), theirs,
        (committed / file).string() + " (regenerate with scripts/reproduce_open_cycle.sh if a change is intended)");
  }
}

TEST_CASE("checkpoints of earlier writers still read, and eval of the final ones reproduces their rows",
          "[paper][cli][checkpoint]") {
  // tests/fixtures/checkpoints_format2 holds format-2 files of the writer before checkpoints
  // were written part by part (EWC's Fisher and anchor, SI's vectors, BC's memory, multitask
  // without a protocol state, a cyclic run's cycle), with their runs' rewards.csv rows; any
  // results/*/checkpoints on this machine are checked the same way. Each R row a checkpoint
  // carries is a row of rewards.csv, and evaluating the final ones gives those rows again.
  std::vector<fs::path> sets;
  for (const char* root : {"/tests/fixtures/checkpoints_format2", "/results"}) {
    for (const auto& entry : fs::directory_iterator(std::string(OTEC_SOURCE_DIR) + root)) {
      if (fs::is_directory(entry.path() / "checkpoints")) sets.push_back(entry.path());
    }
  }
  std::size_t files = 0, fixtures = 0;
  for (const fs::path& set : sets) {
    INFO(set.string());
    // A run that failed (a diverging method) keeps its checkpoints to resume from, but has no
    // rows in the CSVs: such a results set cannot be checked row by row.
    if (fs::exists(set / "runs.csv") && slurp(set / "runs.csv").find(",failed,") != std::string::npos) continue;
    const std::vector<std::string> rows = lines(slurp(set / "rewards.csv"));
    for (const auto& file : fs::recursive_directory_iterator(set / "checkpoints")) {
      if (file.path().extension() != ".nc") continue;
      INFO(file.path().string());
      const otec::Checkpoint c = otec::read_checkpoint(file.path());
      ++files;
      fixtures += set.string().find("fixtures") != std::string::npos ? 1 : 0;
      const std::string run = c.method + "," + otec::format_double(c.lambda) + "," + std::to_string(c.seed) + ",";
      for (std::size_t j = 0; j < c.history.rewards.size(); ++j) {
        for (std::size_t k = 0; k < c.regime_names.size(); ++k) {
          const std::string cells = "," + c.task_order[j] + "," + c.regime_names[k] + "," +
                                    otec::format_double(c.history.rewards[j][k]) + ",";
          CHECK(std::any_of(rows.begin(), rows.end(), [&](const std::string& row) {
            return row.rfind(run, 0) == 0 && row.find(cells) != std::string::npos;
          }));
        }
      }
    }
    TempDir dir;
    const auto ev = run_cli("-q eval --checkpoints " + (set / "checkpoints").string() + " --out " + dir.file("ev"));
    INFO(ev.err);
    REQUIRE(ev.status == 0);
    if (set.string().find("fixtures") != std::string::npos) {
      // The fixtures' checkpoints were trained by an earlier build: eval's rows as this project's
      // reference build computes them are kept beside them (evaluated.csv).
      otec::test::check_rows_against_committed(lines(slurp(dir.path() / "ev/rewards.csv")),
                                               lines(slurp(set / "evaluated.csv")), (set / "evaluated.csv").string());
      continue;
    }
    for (const char* name : {"rewards.csv", "plant.csv"}) {
      if (!fs::exists(set / name)) continue;
      INFO(name);
      const std::vector<std::string> evaluated = lines(slurp(dir.path() / "ev" / name));
      const std::vector<std::string> committed = lines(slurp(set / name));
      const std::set<std::string> all(committed.begin(), committed.end());
      CHECK(evaluated.size() > 1);
      for (const auto& row : evaluated) CHECK(all.count(row) == 1);
    }
  }
  CHECK(fixtures == 5);
  CHECK(files >= fixtures);
}

TEST_CASE("the plant's intakes: the cold water at its cold_intake_depth, the warm water below the surface",
          "[cli][plant]") {
  TempDir dir;
  const auto regimes = [&](const std::string& sets, const std::string& name) {
    const auto r = run_cli("-q regimes " + kSmoke + kOpenCycle + sets + " --out " + dir.file(name));
    INFO(r.err);
    REQUIRE(r.status == 0);
    return otec::CsvFile::read(dir.path() / name / "regimes.csv");
  };
  const otec::CsvFile base = regimes("", "base");  // the intakes at 20 m and 600 m
  const otec::CsvFile deep = regimes("--set plant.cold_intake_depth=1000", "deep");
  const otec::CsvFile intake = regimes("--set plant.warm_intake_depth=75", "intake");
  const otec::CsvFile surface = regimes("--set plant.warm_intake_depth=0", "surface");
  const otec::CsvFile same = regimes("--set data.cold_water.depth=1000", "same");
  for (std::size_t r = 0; r < base.rows(); ++r) {
    const double t_cold = base.number(r, base.column("t_cold_mean")), dt = base.number(r, base.column("delta_t_mean"));
    // The deep water is warmer at 600 m than at 1000 m: a smaller ΔT.
    CHECK(deep.number(r, deep.column("t_cold_mean")) < t_cold - 0.5);
    CHECK(deep.number(r, deep.column("delta_t_mean")) > dt + 0.5);
    // The warm intake at 75 m takes cooler water than at 20 m, the surface warmer; T_c stays.
    CHECK(intake.number(r, intake.column("t_cold_mean")) == t_cold);
    CHECK(intake.number(r, intake.column("delta_t_mean")) < dt);
    CHECK(surface.number(r, surface.column("delta_t_mean")) >= dt);
    // A physical plant's depth is its own key: data.cold_water.depth does not move it.
    CHECK(same.number(r, same.column("t_cold_mean")) == t_cold);
  }
}
