// `ablate`, `--shard K/N` + `merge`, and scripts/slurm_sweep.sh on the smoke config.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "tests/cli_runner.hpp"
#include "tests/synthetic_netcdf.hpp"

using otec::test::lines;
using otec::test::run_cli;
using otec::test::run_shell;
using otec::test::slurp;
using otec::test::TempDir;

namespace {

const std::string kSource = OTEC_SOURCE_DIR;
const std::string kSmoke = kSource + "/configs/smoke.yaml";
// The rows of `method,lambda,` with that prefix removed.
std::set<std::string> rows_of(const std::vector<std::string>& rows, const std::string& prefix) {
  std::set<std::string> out;
  for (const auto& row : rows) {
    if (row.rfind(prefix, 0) == 0) out.insert(row.substr(prefix.size()));
  }
  return out;
}

void require_same_files(const std::filesystem::path& a, const std::filesystem::path& b) {
  for (const char* file : otec::test::kResultFiles) {
    INFO(file);
    REQUIRE(std::filesystem::exists(a / file));
    CHECK(slurp(a / file) == slurp(b / file));
  }
}

}  // namespace

TEST_CASE("ablate gives a row set per λ and its λ = 0 rows equal train --methods ppo", "[cli][ablate]") {
  TempDir dir;
  const auto ablate = run_cli("-q ablate " + kSmoke + " --lambda 0,50,500 --seeds 1,2 --out " + dir.file("ab"));
  INFO(ablate.err);
  REQUIRE(ablate.status == 0);
  CHECK(ablate.out.find("Table V analogue") != std::string::npos);
  for (const char* lambda : {"PPO+EWC  0  ", "PPO+EWC  50  ", "PPO+EWC  500  "}) {
    CHECK(ablate.out.find(lambda) != std::string::npos);
  }
  const auto rewards = lines(slurp(dir.path() / "ab/rewards.csv"));
  CHECK(rewards.size() == 1 + 3 * 2 * 4 * 4);
  CHECK(lines(slurp(dir.path() / "ab/stability_plasticity.csv")).size() == 1 + 3 * 2);
  CHECK(slurp(dir.path() / "ab/config.resolved.yaml").find("methods: [ppo_ewc]") != std::string::npos);

  const auto train = run_cli("-q train " + kSmoke + " --methods ppo --seeds 1,2 --out " + dir.file("ppo"));
  REQUIRE(train.status == 0);
  const auto ppo = rows_of(lines(slurp(dir.path() / "ppo/rewards.csv")), "ppo,0,");
  CHECK(ppo.size() == 2 * 4 * 4);
  CHECK(rows_of(rewards, "ppo_ewc,0,") == ppo);
  CHECK(rows_of(rewards, "ppo_ewc,50,") != ppo);
  const auto ppo_curves = rows_of(lines(slurp(dir.path() / "ppo/learning_curves.csv")), "ppo,0,");
  CHECK(rows_of(lines(slurp(dir.path() / "ab/learning_curves.csv")), "ppo_ewc,0,") == ppo_curves);
}

TEST_CASE("ablate without --lambda sweeps experiment.ablation_lambda into results/<name>/ablation", "[cli][ablate]") {
  TempDir dir;
  const auto r = run_shell("cd " + dir.path().string() + " && " + OTEC_CRL_BIN + " -q ablate " + kSmoke +
                           " --seeds 3 --tasks T1 --set experiment.ablation_lambda=[0,7]");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto sp = lines(slurp(dir.path() / "results/smoke/ablation/stability_plasticity.csv"));
  REQUIRE(sp.size() == 3);
  CHECK(sp[1].rfind("ppo_ewc,0,3,", 0) == 0);
  CHECK(sp[2].rfind("ppo_ewc,7,3,", 0) == 0);
}

TEST_CASE("shards 1/2 and 2/2 merged are byte-identical to the unsharded run", "[cli][shard][merge]") {
  TempDir dir;
  const std::string flags = " --methods ppo,ppo_ewc --lambda 0,50 --seeds 1,2 ";
  REQUIRE(run_cli("-q train " + kSmoke + flags + "--out " + dir.file("whole")).status == 0);
  const auto one = run_cli("-q train " + kSmoke + flags + "--shard 1/2 --out " + dir.file("s1"));
  INFO(one.err);
  REQUIRE(one.status == 0);
  REQUIRE(run_cli("-q train " + kSmoke + flags + "--shard 2/2 --out " + dir.file("s2")).status == 0);
  // Runs in matrix order: ppo s1, ppo s2, ewc0 s1, ewc0 s2, ewc50 s1, ewc50 s2; shard 1 has every other one.
  CHECK(lines(slurp(dir.path() / "s1/stability_plasticity.csv")).size() == 1 + 3);
  CHECK(std::filesystem::exists(dir.path() / "s1/checkpoints/ppo_l0_s1"));
  CHECK_FALSE(std::filesystem::exists(dir.path() / "s1/checkpoints/ppo_l0_s2"));

  const auto merged = run_cli("-q merge " + dir.file("merged") + " " + dir.file("s2") + " " + dir.file("s1"));
  INFO(merged.err);
  REQUIRE(merged.status == 0);
  require_same_files(dir.path() / "whole", dir.path() / "merged");
  CHECK(std::filesystem::exists(dir.path() / "merged/checkpoints/ppo_l0_s2/after_T4.nc"));
  CHECK(std::filesystem::exists(dir.path() / "merged/checkpoints/ppo_ewc_l50_s1/after_T4.nc"));

  SECTION("a merged directory reproduces itself") {
    REQUIRE(run_cli("-q merge " + dir.file("again") + " " + dir.file("merged")).status == 0);
    require_same_files(dir.path() / "whole", dir.path() / "again");
  }
  SECTION("a missing shard, a shard given twice or another experiment's shard is a status-2 error") {
    const auto missing = run_cli("-q merge " + dir.file("m") + " " + dir.file("s1"));
    CHECK(missing.status == 2);
    CHECK(missing.err.find("run ppo seed 2 is missing") != std::string::npos);
    const auto twice = run_cli("-q merge " + dir.file("m") + " " + dir.file("s1") + " " + dir.file("s1"));
    CHECK(twice.status == 2);
    CHECK(twice.err.find("is in both") != std::string::npos);
    REQUIRE(
        run_cli("-q train " + kSmoke + flags + "--shard 2/2 --set experiment.sp_alpha=0.9 --out " + dir.file("other"))
            .status == 0);
    const auto other = run_cli("-q merge " + dir.file("m") + " " + dir.file("s1") + " " + dir.file("other"));
    CHECK(other.status == 2);
    CHECK(other.err.find("differs from") != std::string::npos);
    const auto not_results = run_cli("-q merge " + dir.file("m") + " " + kSource + "/configs");
    CHECK(not_results.status == 2);
    CHECK(not_results.err_lines().size() == 1);
    CHECK_FALSE(std::filesystem::exists(dir.path() / "m"));
  }
}

TEST_CASE("shard values that select nothing or make no sense are status-2 errors", "[cli][shard]") {
  TempDir dir;
  for (const char* shard : {"3/2", "0/2", "2", "a/b", "1/0"}) {
    INFO(shard);
    const auto r = run_cli(std::string("-q train ") + kSmoke + " --shard " + shard + " --out " + dir.file("o"));
    CHECK(r.status == 2);
    CHECK(r.err.find("--shard") != std::string::npos);
  }
  const auto empty = run_cli("-q train " + kSmoke + " --methods ppo --seeds 1 --shard 2/3 --out " + dir.file("o"));
  CHECK(empty.status == 2);
  CHECK(empty.err.find("selects no run of the 1 in the run matrix") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir.path() / "o"));
}

TEST_CASE("scripts/slurm_sweep.sh: an array of shards and a merge give the unsharded bytes", "[cli][slurm]") {
  TempDir dir;
  const std::string flags = " --lambda 0,50 --seeds 1,2 --tasks T1,T2";
  REQUIRE(run_cli("-q ablate " + kSmoke + flags + " --out " + dir.file("whole")).status == 0);
  const auto r = run_shell("OTEC_CRL=" OTEC_CRL_BIN " SBATCH=" + kSource + "/tests/fake_sbatch.sh CPUS=1 " + kSource +
                           "/scripts/slurm_sweep.sh -n 3 -c ablate -o " + dir.file("sweep") + " " + kSmoke + flags);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("3 shards of ablate") != std::string::npos);
  require_same_files(dir.path() / "whole", dir.path() / "sweep/merged");
  const auto bad = run_shell(kSource + "/scripts/slurm_sweep.sh -n x " + kSmoke);
  CHECK(bad.status == 2);
}
