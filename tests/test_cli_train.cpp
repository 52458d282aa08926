// `otec-crl train` and `otec-crl eval` end to end on the smoke config: the files of
// docs/commands.md, their schemas and sizes, determinism across thread counts, checkpoints.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "tests/cli_runner.hpp"
#include "tests/committed_results.hpp"
#include "tests/synthetic_netcdf.hpp"

using otec::test::expect_input_error;
using otec::test::lines;
using otec::test::run_cli;
using otec::test::slurp;
using otec::test::TempDir;

namespace {

const std::string kSmoke = std::string(OTEC_SOURCE_DIR) + "/configs/smoke.yaml";
}  // namespace

TEST_CASE("train writes every file of docs/commands.md with full matrices, the same bytes on 1 or 2 threads",
          "[cli][train][determinism]") {
  TempDir dir;
  const std::string flags = " --methods ppo,ppo_ewc --lambda 0,50 --seeds 1,2 ";
  const auto one = run_cli("-q train " + kSmoke + flags + "--threads 1 --out " + dir.file("one"));
  INFO(one.err);
  REQUIRE(one.status == 0);
  const auto two = run_cli("-q train " + kSmoke + flags + "--threads 2 --out " + dir.file("two"));
  REQUIRE(two.status == 0);
  for (const char* file : otec::test::kResultFiles) {
    INFO(file);
    REQUIRE(std::filesystem::exists(dir.path() / "one" / file));
    CHECK(slurp(dir.path() / "one" / file) == slurp(dir.path() / "two" / file));
  }
  CHECK(one.out.find("Table IV analogue") != std::string::npos);
  CHECK(one.out.find("PPO+EWC λ=50 (n=2)") != std::string::npos);

  // Runs: PPO × 2 seeds + PPO+EWC × 2 λ × 2 seeds = 6; rewards: 6 × 4 tasks × 4 regimes.
  const auto rewards = lines(slurp(dir.path() / "one/rewards.csv"));
  CHECK(rewards.front() == "method,lambda,seed,trained_through,task,avg_reward,oracle_reward,random_reward,normalized");
  CHECK(rewards.size() == 1 + 6 * 4 * 4);
  const auto forgetting = lines(slurp(dir.path() / "one/forgetting.csv"));
  CHECK(forgetting.front() == "method,lambda,seed,task,forgetting");
  CHECK(forgetting.size() == 1 + 6 * 3);
  const auto sp = lines(slurp(dir.path() / "one/stability_plasticity.csv"));
  CHECK(sp.front() == "method,lambda,seed,S,P,J_SP,avg_final");
  CHECK(sp.size() == 1 + 6);
  const auto curves = lines(slurp(dir.path() / "one/learning_curves.csv"));
  CHECK(curves.front() == "method,lambda,seed,training_task,step,eval_task,avg_reward");
  CHECK(curves.size() == 1 + 6 * 4 * 2 * 4);  // 2 rollouts of 32 steps per task, 4 regimes each
  const auto summary = lines(slurp(dir.path() / "one/summary.csv"));
  CHECK(summary.front() == "method,lambda,metric,trained_through,task,mean,std,n,ci_low,ci_high");
  // Per method × λ: 16 avg_reward + 16 normalized + 3 forgetting + 5 scalars, and Continual World's
  // metrics: 3 normalized forgetting + A, mean normalized forgetting and backward transfer (no
  // single_task runs, hence no forward transfer).
  CHECK(summary.size() == 1 + 3 * (16 + 16 + 3 + 5 + 3 + 3));
  for (std::size_t i = 1; i < summary.size(); ++i) {
    INFO(summary[i]);
    std::vector<std::string> cells;
    std::stringstream row(summary[i]);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    REQUIRE(cells.size() == 10);
    // The interval brackets the mean.
    CHECK(std::stod(cells[8]) <= std::stod(cells[5]) + 1e-12);
    CHECK(std::stod(cells[5]) <= std::stod(cells[9]) + 1e-12);
  }
  const auto continual = lines(slurp(dir.path() / "one/continual_metrics.csv"));
  CHECK(continual.front() ==
        "method,lambda,seed,A,mean_forgetting_normalized,backward_transfer,mean_forward_transfer,mean_auc_diff,"
        "reference");
  CHECK(continual.size() == 1 + 6);
  CHECK(continual[1].substr(continual[1].size() - 10) == ",,,missing");
  CHECK(slurp(dir.path() / "one/config.resolved.yaml").find("lambda: [0, 50]") != std::string::npos);

  // λ = 0 is PPO bit for bit: the same rows but for the method name.
  std::set<std::string> ppo, ewc0;
  for (const auto& row : rewards) {
    if (row.rfind("ppo,0,", 0) == 0) ppo.insert(row.substr(4));
    if (row.rfind("ppo_ewc,0,", 0) == 0) ewc0.insert(row.substr(8));
  }
  CHECK(ppo.size() == 32);
  CHECK(ppo == ewc0);

  // Checkpoints after every task of every run.
  CHECK(std::filesystem::exists(dir.path() / "one/checkpoints/ppo_ewc_l50_s2/after_T3.nc"));
  CHECK(std::filesystem::exists(dir.path() / "one/checkpoints/ppo_l0_s1/after_T4.nc"));

  SECTION("eval on the training config reproduces the final rows of rewards.csv exactly") {
    const auto ev = run_cli("-q eval --checkpoints " + dir.file("one/checkpoints") + " --out " + dir.file("ev"));
    INFO(ev.err);
    REQUIRE(ev.status == 0);
    std::set<std::string> final_rows, evaluated;
    for (const auto& row : rewards) {
      if (row.find(",T4,T") != std::string::npos) final_rows.insert(row);
    }
    const auto ev_rows = lines(slurp(dir.path() / "ev/rewards.csv"));
    CHECK(ev_rows.front() == rewards.front());
    evaluated.insert(ev_rows.begin() + 1, ev_rows.end());
    CHECK(final_rows.size() == 6 * 4);
    CHECK(evaluated == final_rows);
    const auto all =
        run_cli("-q eval --all --checkpoints " + dir.file("one/checkpoints") + " --out " + dir.file("all"));
    REQUIRE(all.status == 0);
    CHECK(lines(slurp(dir.path() / "all/rewards.csv")).size() == rewards.size());
  }
  SECTION("eval with a config of another network shape fails cleanly") {
    const auto ev = run_cli("-q eval --checkpoints " + dir.file("one/checkpoints") + " --config " + kSmoke +
                            " --set network.hidden=[8] --out " + dir.file("bad"));
    CHECK(ev.status == 2);
    CHECK(ev.err_lines().size() == 1);
    CHECK(ev.err.find("checkpoint network 16x16 relu does not match the config's network 8 relu") != std::string::npos);
  }
  SECTION("an existing non-empty --out is refused unless --force") {
    const auto again = run_cli("-q train " + kSmoke + " --seeds 1 --out " + dir.file("one"));
    CHECK(again.status == 2);
    CHECK(again.err.find("already holds results; use --force") != std::string::npos);
    const auto forced = run_cli("-q train " + kSmoke + " --seeds 1 --methods ppo --force --out " + dir.file("one"));
    CHECK(forced.status == 0);
    CHECK(lines(slurp(dir.path() / "one/rewards.csv")).size() == 1 + 16);
    CHECK_FALSE(std::filesystem::exists(dir.path() / "one/checkpoints/ppo_ewc_l50_s2"));
  }
}

TEST_CASE("train --tasks trains a subset in the given order", "[cli][train]") {
  TempDir dir;
  const auto r = run_cli("-q train " + kSmoke + " --methods ppo --seeds 3 --tasks T2,T1 --out " + dir.file("o"));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto rewards = lines(slurp(dir.path() / "o/rewards.csv"));
  CHECK(rewards.size() == 1 + 2 * 4);
  CHECK(rewards[1].rfind("ppo,0,3,T2,T1,", 0) == 0);
  CHECK(rewards[5].rfind("ppo,0,3,T1,T1,", 0) == 0);
  CHECK(lines(slurp(dir.path() / "o/forgetting.csv")).size() == 2);  // T2 only
}

// (The flags every sweep command shares are checked in test_robustness.cpp.)
TEST_CASE("train and eval reject bad flags with status 2 and one line", "[cli][train][errors]") {
  TempDir dir;
  const std::pair<std::string, std::string> cases[] = {
      {"train " + kSmoke + " --tasks T9", "--tasks: no regime 'T9'"},
      {"train " + kSmoke + " --seeds abc", "--seeds abc: expected a range"},
      {"train " + kSmoke + " --methods foo", "--methods: unknown method 'foo'"},
      {"train " + kSmoke + " --set ppo.n_steps=1", "ppo.n_steps: must be at least 2"},
      {"train " + kSmoke + " --set experiment.methods=[ddpg]", "experiment.methods: unknown method 'ddpg'"},
      {"train " + kSmoke + " --set ppo.learning_rate=fast", "expected a number, got 'fast'"},
      {"eval --checkpoints " + dir.file("none"), "not a directory"},
      {"eval --checkpoints " + dir.path().string(), "holds no after_<task>.nc checkpoint"},
  };
  for (const auto& [command, message] : cases) {
    INFO(command);
    expect_input_error(run_cli("-q " + command + " --out " + dir.file("out")), message);
  }
}

// The paper's full experiment (10 runs, ~10 s per thread count): run with `ctest -L long`.
TEST_CASE("paper config: 1 and 2 threads give identical bytes, eval reproduces the final rows", "[long][cli][train]") {
  TempDir dir;
  const std::string paper = std::string(OTEC_SOURCE_DIR) + "/configs/paper.yaml";
  const auto one = run_cli("-q train " + paper + " --threads 1 --out " + dir.file("one"));
  INFO(one.err);
  REQUIRE(one.status == 0);
  const auto two = run_cli("-q train " + paper + " --threads 2 --out " + dir.file("two"));
  REQUIRE(two.status == 0);
  for (const char* file : otec::test::kResultFiles) {
    INFO(file);
    CHECK(slurp(dir.path() / "one" / file) == slurp(dir.path() / "two" / file));
  }
  const auto rewards = lines(slurp(dir.path() / "one/rewards.csv"));
  CHECK(rewards.size() == 1 + 2 * 5 * 4 * 4);
  const auto ev = run_cli("-q eval --checkpoints " + dir.file("one/checkpoints") + " --out " + dir.file("ev"));
  REQUIRE(ev.status == 0);
  std::set<std::string> final_rows;
  for (const auto& row : rewards) {
    if (row.find(",T4,T") != std::string::npos) final_rows.insert(row);
  }
  const auto ev_rows = lines(slurp(dir.path() / "ev/rewards.csv"));
  CHECK(std::set<std::string>(ev_rows.begin() + 1, ev_rows.end()) == final_rows);
}

TEST_CASE("configs/paper.yaml reproduces the committed results/paper byte for byte (train and ablate)",
          "[paper][cli][train]") {
  TempDir dir;
  const std::string paper = std::string(OTEC_SOURCE_DIR) + "/configs/paper.yaml";
  const std::filesystem::path committed = std::string(OTEC_SOURCE_DIR) + "/results/paper";
  REQUIRE(run_cli("-q train " + paper + " --out " + dir.file("train")).status == 0);
  REQUIRE(run_cli("-q ablate " + paper + " --out " + dir.file("ablate")).status == 0);
  for (const auto& [ours, theirs] :
       {std::pair{dir.path() / "train", committed}, std::pair{dir.path() / "ablate", committed / "ablation"}}) {
    otec::test::check_against_committed(ours, theirs,
                                        {std::begin(otec::test::kResultFiles), std::end(otec::test::kResultFiles)},
                                        "regenerate with scripts/reproduce_paper.sh");
  }
}
