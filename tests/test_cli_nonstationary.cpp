// The non-stationary protocols from the command line (docs/experiments.md): cyclic outputs and their
// shape, consolidation at intervals of N against known boundaries, the shift schedule at equal
// distances against a constant λ, interrupt → --resume under each protocol, bad input.
#include <catch2/catch.hpp>
#include <filesystem>
#include <set>

#include "core/common/csv_reader.hpp"
#include "tests/cli_runner.hpp"
#include "tests/committed_results.hpp"
#include "tests/synthetic_netcdf.hpp"

using otec::test::lines;
using otec::test::run_cli;
using otec::test::slurp;
using otec::test::TempDir;

namespace {

namespace fs = std::filesystem;
const std::string kSmoke = std::string(OTEC_SOURCE_DIR) + "/configs/smoke.yaml";
// What a non-stationary run writes beside the result files (the smoke config's tasks are 64
// env steps: two rollouts of 32).
const char* const kStreamFiles[] = {"online_metrics.csv", "consolidations.csv"};

// One column of a CSV text, by its header name (the project's own reader).
std::vector<std::string> column(const std::string& csv, const std::string& name) {
  const otec::CsvFile file = otec::CsvFile::parse(csv, "test csv");
  const std::size_t index = file.column(name);
  std::vector<std::string> out;
  for (std::size_t r = 0; r < file.rows(); ++r) out.push_back(file.text(r, index));
  return out;
}

}  // namespace

TEST_CASE("cyclic: R after every task of every cycle, a cycle column, and the cycle metrics", "[cli][nonstationary]") {
  TempDir dir;
  const std::string out = dir.file("cyc");
  const auto r = run_cli("-q train " + kSmoke + " --methods ppo,ppo_ewc --seeds 1 --set experiment.protocol=cyclic" +
                         " --set experiment.cycles=3 --out " + out);
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::string rewards = slurp(fs::path(out) / "rewards.csv");
  CHECK(lines(rewards).front() ==
        "method,lambda,seed,cycle,trained_through,task,avg_reward,oracle_reward,random_reward,normalized");
  CHECK(lines(rewards).size() == 1 + 2 * 3 * 4 * 4);  // 2 runs × 3 cycles × 4 tasks × 4 regimes
  const auto cycles = column(rewards, "cycle");
  CHECK(std::set<std::string>(cycles.begin(), cycles.end()) == std::set<std::string>{"1", "2", "3"});
  const auto curve_cycles = column(slurp(fs::path(out) / "learning_curves.csv"), "cycle");
  CHECK(std::set<std::string>(curve_cycles.begin(), curve_cycles.end()) == std::set<std::string>{"1", "2", "3"});
  // Cycles 2 and 3 of each of the four tasks, per run.
  const std::string returns = slurp(fs::path(out) / "cycle_metrics.csv");
  CHECK(lines(returns).front() == "method,lambda,seed,cycle,task,forgetting,relearn_steps");
  CHECK(lines(returns).size() == 1 + 2 * 2 * 4);
  CHECK(lines(slurp(fs::path(out) / "consolidations.csv")).size() == 1 + 3 * 4);  // ppo_ewc at every task end
  // One checkpoint per task position: the cycle names it.
  for (int cycle = 1; cycle <= 3; ++cycle) {
    CHECK(
        fs::exists(fs::path(out) / "checkpoints/ppo_ewc_l30_s1" / ("after_T4_cycle" + std::to_string(cycle) + ".nc")));
  }
  const std::string summary = slurp(fs::path(out) / "summary.csv");
  CHECK(summary.find(",relearn_steps,") != std::string::npos);
  CHECK(summary.find(",online_normalized,") != std::string::npos);
  // eval --all on the checkpoints: every task position, its cycle named.
  const auto ev = run_cli("-q eval --all --checkpoints " + out + "/checkpoints --out " + dir.file("ev"));
  INFO(ev.err);
  REQUIRE(ev.status == 0);
  const std::string evaluated = slurp(dir.path() / "ev/rewards.csv");
  CHECK(lines(evaluated).front().rfind("method,lambda,seed,cycle,trained_through", 0) == 0);
  CHECK(lines(evaluated).size() == 1 + 2 * 3 * 4 * 4);
  CHECK(evaluated.find("ppo_ewc,30,1,3,T4,T4,") != std::string::npos);
  // The results read back: report works on them.
  const auto report = run_cli("-q report " + out);
  INFO(report.err);
  CHECK(report.status == 0);
  const std::string md = slurp(fs::path(out) / "report.md");
  CHECK(md.find("### Stream — the non-stationary protocol") != std::string::npos);
  CHECK(md.find("Protocol `cyclic` (3 cycles)") != std::string::npos);
  CHECK(md.find("| PPO+EWC λ = 30 | 3 | ") != std::string::npos);  // the cycle table's row for cycle 3
}

TEST_CASE("consolidating every N env steps is consolidating at the known boundaries", "[cli][nonstationary]") {
  TempDir dir;
  const std::string flags = " --methods ppo_ewc,ppo_si --seeds 1 ";
  const auto boundary = run_cli("-q train " + kSmoke + flags + "--set cl.lambda_schedule=shift --out " + dir.file("b"));
  const auto interval = run_cli("-q train " + kSmoke + flags +
                                "--set cl.lambda_schedule=shift --set cl.consolidate=interval "
                                "--set cl.consolidate_every=64 --out " +
                                dir.file("i"));
  INFO(boundary.err << interval.err);
  REQUIRE(boundary.status == 0);
  REQUIRE(interval.status == 0);
  const auto steps_b = column(slurp(dir.path() / "b/consolidations.csv"), "step");
  const auto steps_i = column(slurp(dir.path() / "i/consolidations.csv"), "step");
  CHECK(steps_b == std::vector<std::string>{"64", "128", "192", "256", "64", "128", "192", "256"});
  CHECK(steps_i == steps_b);
  // Under the constant λ the runs are the same runs.
  const auto constant_b = run_cli("-q train " + kSmoke + flags + "--out " + dir.file("cb"));
  const auto constant_i =
      run_cli("-q train " + kSmoke + flags + "--set cl.consolidate=interval --set cl.consolidate_every=64 --out " +
              dir.file("ci"));
  REQUIRE(constant_b.status == 0);
  REQUIRE(constant_i.status == 0);
  CHECK(slurp(dir.path() / "cb/rewards.csv") == slurp(dir.path() / "ci/rewards.csv"));
  CHECK(slurp(dir.path() / "cb/learning_curves.csv") == slurp(dir.path() / "ci/learning_curves.csv"));
}

TEST_CASE("the shift schedule at equal distances is the constant λ, bit for bit", "[cli][nonstationary]") {
  TempDir dir;
  // T1, T2, T1, T2: every consecutive pair is the same two distributions, so W1 is one value.
  const std::string flags = " --methods ppo_ewc,ppo_mas --seeds 1 --tasks T1,T2,T1,T2 ";
  const auto shift = run_cli("-q train " + kSmoke + flags + "--set cl.lambda_schedule=shift --out " + dir.file("s"));
  const auto fixed = run_cli("-q train " + kSmoke + flags + "--out " + dir.file("f"));
  INFO(shift.err);
  REQUIRE(shift.status == 0);
  REQUIRE(fixed.status == 0);
  for (const char* file : {"rewards.csv", "learning_curves.csv", "forgetting.csv", "continual_metrics.csv"}) {
    INFO(file);
    CHECK(slurp(dir.path() / "s" / file) == slurp(dir.path() / "f" / file));
  }
  const auto w1 = column(slurp(dir.path() / "s/consolidations.csv"), "w1");
  CHECK(w1.size() == 8);
  CHECK(w1[0] == w1[1]);
  CHECK(w1[1] == w1[2]);
  CHECK(w1[3].empty());  // after the last task nothing follows
  // On the paper's order the distances differ, and so do the strengths, around the configured mean.
  const auto paper = run_cli("-q train " + kSmoke + " --methods ppo_ewc --seeds 1 --set cl.lambda_schedule=shift " +
                             "--set ewc.lambda=30 --out " + dir.file("p"));
  REQUIRE(paper.status == 0);
  const auto strengths = column(slurp(dir.path() / "p/consolidations.csv"), "strength");
  REQUIRE(strengths.size() == 4);
  const double mean = (std::stod(strengths[0]) + std::stod(strengths[1]) + std::stod(strengths[2])) / 3.0;
  CHECK(mean == Approx(30.0));
  CHECK(strengths[0] != strengths[1]);
}

TEST_CASE("interrupt → --resume gives the uninterrupted bytes under every protocol", "[cli][nonstationary][resume]") {
  TempDir dir;
  const std::string flags = " --methods ppo,ppo_ewc,ppo_si,ppo_bc --seeds 3 --threads 4" +
                            std::string(" --set experiment.timesteps_per_task=6000 --set network.hidden=[32,32] ");
  const std::string protocols[] = {
      "--set experiment.protocol=gradual --set experiment.transition_steps=2000",
      "--set experiment.protocol=cyclic --set experiment.cycles=2",
      "--set cl.consolidate=detected --set cl.lambda_schedule=shift --set cl.detector.threshold=3 "
      "--set cl.detector.min_gap=16"};
  int i = 0;
  for (const auto& protocol : protocols) {
    INFO(protocol);
    const std::string whole = dir.file("whole" + std::to_string(i)), cut = dir.file("cut" + std::to_string(i));
    ++i;
    std::string train = "-q train " + kSmoke;
    train.append(flags).append(protocol).append(" --out ");
    const auto full = run_cli(train + whole);
    INFO(full.err);
    REQUIRE(full.status == 0);
    const bool cyclic = protocol.find("cyclic") != std::string::npos;
    const std::string marker =
        cut + "/.checkpoints.partial/ppo_si_l100_s3/" + (cyclic ? "after_T1_cycle1.nc" : "after_T1.nc");
    const auto first = otec::test::interrupt_when(train + cut, marker, "INT");
    INFO(first.err);
    REQUIRE(first.status == 130);
    const auto last = run_cli(train + cut + " --resume");
    INFO(last.err);
    REQUIRE(last.status == 0);
    for (const char* file : otec::test::kResultFiles) {
      INFO(file);
      CHECK(slurp(fs::path(cut) / file) == slurp(fs::path(whole) / file));
    }
    for (const char* file : kStreamFiles) {
      INFO(file);
      CHECK(slurp(fs::path(cut) / file) == slurp(fs::path(whole) / file));
    }
  }
}

TEST_CASE("bad protocol settings are input errors naming the key", "[cli][nonstationary]") {
  TempDir dir;
  otec::test::expect_input_error(
      run_cli("-q train " + kSmoke + " --set experiment.protocol=seasonal --out " + dir.file("x")),
      "experiment.protocol");
  otec::test::expect_input_error(
      run_cli("-q train " + kSmoke + " --set experiment.protocol=gradual --set experiment.transition_steps=65 --out " +
              dir.file("x")),
      "experiment.transition_steps: must lie in 1..64");
  otec::test::expect_input_error(
      run_cli("-q train " + kSmoke + " --set experiment.protocol=cyclic --methods ppo,multitask --out " +
              dir.file("x")),
      "the reference multitask is defined for the sequential protocol only");
  otec::test::expect_input_error(
      run_cli("-q train " + kSmoke + " --set cl.consolidate=sometimes --out " + dir.file("x")), "cl.consolidate");
  otec::test::expect_input_error(
      run_cli("-q train " + kSmoke + " --set cl.detector.threshold=0 --out " + dir.file("x")), "cl.detector.threshold");
  CHECK_FALSE(fs::exists(dir.path() / "x"));
}

TEST_CASE("configs/nonstationary.yaml reproduces committed settings of results/nonstationary byte for byte",
          "[paper][cli][nonstationary]") {
  TempDir dir;
  const std::string config = std::string(OTEC_SOURCE_DIR) + "/configs/nonstationary.yaml";
  const fs::path committed = std::string(OTEC_SOURCE_DIR) + "/results/nonstationary";
  // Two of the script's settings (the others take longer; the script rewrites them all).
  const std::pair<const char*, const char*> settings[] = {
      {"gradual", " --set experiment.protocol=gradual"},
      {"detected_shift", " --set cl.consolidate=detected --methods ppo_ewc --set cl.lambda_schedule=shift"}};
  for (const auto& [name, flags] : settings) {
    const auto r = run_cli("-q train " + config + flags + " --out " + dir.file(name));
    INFO(r.err);
    REQUIRE(r.status == 0);
    std::vector<std::string> files(std::begin(otec::test::kResultFiles), std::end(otec::test::kResultFiles));
    files.insert(files.end(), {"online_metrics.csv", "consolidations.csv"});
    if (std::string(name) == "detected_shift") files.emplace_back("detection.csv");
    otec::test::check_against_committed(dir.path() / name, committed / name, files,
                                        "regenerate with scripts/reproduce_nonstationary.sh");
  }
}

TEST_CASE("shards of a non-stationary sweep merge to the unsharded bytes", "[cli][nonstationary][merge]") {
  TempDir dir;
  // Cyclic with detected boundaries and the shift schedule: every file of docs/experiments.md at once.
  const std::string flags =
      " --methods ppo,ppo_ewc,ppo_si --seeds 1,2 --set experiment.protocol=cyclic --set experiment.cycles=2"
      " --set cl.consolidate=detected --set cl.lambda_schedule=shift --set cl.detector.threshold=3"
      " --set cl.detector.min_gap=16 ";
  REQUIRE(run_cli("-q train " + kSmoke + flags + "--out " + dir.file("whole")).status == 0);
  REQUIRE(run_cli("-q train " + kSmoke + flags + "--shard 1/2 --out " + dir.file("s1")).status == 0);
  REQUIRE(run_cli("-q train " + kSmoke + flags + "--shard 2/2 --out " + dir.file("s2")).status == 0);
  const auto merged = run_cli("-q merge " + dir.file("merged") + " " + dir.file("s1") + " " + dir.file("s2"));
  INFO(merged.err);
  REQUIRE(merged.status == 0);
  std::vector<std::string> files(std::begin(otec::test::kResultFiles), std::end(otec::test::kResultFiles));
  files.insert(files.end(), {"online_metrics.csv", "consolidations.csv", "detection.csv", "cycle_metrics.csv"});
  for (const auto& file : files) {
    INFO(file);
    REQUIRE(fs::exists(dir.path() / "whole" / file));
    CHECK(slurp(dir.path() / "merged" / file) == slurp(dir.path() / "whole" / file));
  }
  CHECK(fs::exists(dir.path() / "merged/checkpoints/ppo_si_l100_s2/after_T4_cycle2.nc"));
}

TEST_CASE("a detector that never fires misses every boundary, and says so", "[cli][nonstationary]") {
  TempDir dir;
  const auto r = run_cli("-q train " + kSmoke + " --methods ppo,ppo_ewc --seeds 1 --set cl.consolidate=detected" +
                         " --set cl.detector.threshold=1e9 --out " + dir.file("quiet"));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto rows = lines(slurp(dir.path() / "quiet/detection.csv"));
  REQUIRE(rows.size() == 2);  // ppo_ewc only: PPO has nothing to consolidate
  CHECK(rows[1] == "ppo_ewc,30,1,0,3,0,3,0,,");
  CHECK(lines(slurp(dir.path() / "quiet/consolidations.csv")).size() == 1);  // the header alone
  CHECK(slurp(dir.path() / "quiet/summary.csv").find("ppo_ewc,30,missed_boundaries,,,3,") != std::string::npos);
}
