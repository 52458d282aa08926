// The method family from the command line: each method's own strength or --lambda for all,
// `ablate --method`, interrupt → --resume to the same bytes and `eval` for every method.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "core/common/csv_reader.hpp"
#include "core/common/format.hpp"
#include "core/experiment/checkpoint.hpp"
#include "core/experiment/method_table.hpp"
#include "core/experiment/metrics.hpp"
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
// Every method of the table that runs on the smoke config's plant (all but the controllers,
// which have their own tests): a new entry is run, resumed and evaluated without editing this.
std::vector<std::string> learning_methods() {
  std::vector<std::string> names;
  for (const auto& m : otec::known_methods()) {
    if (m.kind != otec::MethodKind::controller) names.push_back(m.name);
  }
  return names;
}
const std::string kAllMethods = otec::join(learning_methods(), ",");
const std::size_t kMethodCount = learning_methods().size();
// SAC takes a gradient step per env step: on minibatches of 16 its runs here cost what PPO's do.
const std::string kSmallSacMinibatch = " --set sac.batch_size=16";

// The `method,lambda` prefixes of runs.csv's rows.
std::set<std::string> run_labels(const fs::path& out) {
  std::set<std::string> labels;
  const auto rows = lines(slurp(out / "runs.csv"));
  for (std::size_t i = 1; i < rows.size(); ++i)
    labels.insert(rows[i].substr(0, rows[i].find(',', rows[i].find(',') + 1)));
  return labels;
}

}  // namespace

TEST_CASE("each method runs at its own strength unless --lambda sets all of them", "[cli][methods]") {
  TempDir dir;
  const auto own = run_cli("-q train " + kSmoke + " --seeds 1 --methods ppo,ppo_l2,ppo_si,ppo_ewc --set l2.lambda=3" +
                           " --set si.lambda=0.5 --out " + dir.file("own"));
  INFO(own.err);
  REQUIRE(own.status == 0);
  CHECK(run_labels(dir.path() / "own") == std::set<std::string>{"ppo,0", "ppo_l2,3", "ppo_si,0.5", "ppo_ewc,30"});
  CHECK(own.out.find("PPO+SI λ=0.5 (n=1)") != std::string::npos);
  const auto all = run_cli("-q train " + kSmoke + " --seeds 1 --methods ppo,ppo_mas,ppo_l2_init --lambda 2,4 --out " +
                           dir.file("all"));
  REQUIRE(all.status == 0);
  CHECK(run_labels(dir.path() / "all") ==
        std::set<std::string>{"ppo,0", "ppo_mas,2", "ppo_mas,4", "ppo_l2_init,2", "ppo_l2_init,4"});
  otec::test::expect_input_error(run_cli("-q train " + kSmoke + " --methods ppo,ppo_foo --out " + dir.file("x")),
                                 "--methods: unknown method 'ppo_foo'");
  otec::test::expect_input_error(
      run_cli("-q train " + kSmoke + " --set experiment.methods=[ppo_bar] --out " + dir.file("x")), "ppo_bar");
  otec::test::expect_input_error(run_cli("-q train " + kSmoke + " --set si.damping=0 --out " + dir.file("x")),
                                 "si.damping");
  otec::test::expect_input_error(run_cli("-q train " + kSmoke + " --set mas.lambda=-1 --out " + dir.file("x")),
                                 "mas.lambda");
  CHECK_FALSE(fs::exists(dir.path() / "x"));
  const auto help = run_cli("train --help");
  CHECK(help.out.find("ppo_si          [si] ") != std::string::npos);
}

TEST_CASE("ablate --method sweeps any regularized method and its λ = 0 rows are PPO rows", "[cli][ablate][methods]") {
  TempDir dir;
  const auto si = run_cli("-q ablate " + kSmoke + " --method ppo_si --lambda 0,5 --seeds 1,2 --out " + dir.file("si"));
  INFO(si.err);
  REQUIRE(si.status == 0);
  CHECK(si.out.find("Table V analogue: PPO+SI strength λ") != std::string::npos);
  CHECK(run_labels(dir.path() / "si") == std::set<std::string>{"ppo_si,0", "ppo_si,5"});
  REQUIRE(run_cli("-q train " + kSmoke + " --methods ppo --seeds 1,2 --out " + dir.file("ppo")).status == 0);
  std::set<std::string> ppo, si0;
  for (const auto& row : lines(slurp(dir.path() / "ppo/rewards.csv"))) {
    if (row.rfind("ppo,0,", 0) == 0) ppo.insert(row.substr(6));
  }
  for (const auto& row : lines(slurp(dir.path() / "si/rewards.csv"))) {
    if (row.rfind("ppo_si,0,", 0) == 0) si0.insert(row.substr(9));
  }
  CHECK(ppo.size() == 2 * 4 * 4);
  CHECK(si0 == ppo);
  otec::test::expect_input_error(run_cli("-q ablate " + kSmoke + " --method ppo --out " + dir.file("x")),
                                 "--method ppo: has no strength");
  otec::test::expect_input_error(run_cli("-q ablate " + kSmoke + " --method sgd --out " + dir.file("x")),
                                 "--method: unknown method 'sgd'");
}

TEST_CASE("every method survives interrupt → --resume with identical bytes, and eval reads its checkpoints",
          "[cli][methods][resume]") {
  TempDir dir;
  // All runs at once (one thread each), long enough to be stopped after their first task.
  const std::string flags =
      " --methods " + kAllMethods + " --lambda 20 --seeds 3 --threads " + std::to_string(kMethodCount) +
      " --set experiment.timesteps_per_task=12000 --set network.hidden=[32,32]" + kSmallSacMinibatch;
  const auto whole = run_cli("-q train " + kSmoke + flags + " --out " + dir.file("whole"));
  INFO(whole.err);
  REQUIRE(whole.status == 0);

  const std::string cut = dir.file("cut");
  const std::string marker = cut + "/.checkpoints.partial/ppo_si_l20_s3/after_T1.nc";
  const auto first = otec::test::interrupt_when("-q train " + kSmoke + flags + " --out " + cut, marker, "INT");
  INFO(first.err);
  REQUIRE(first.status == 130);
  const auto statuses = lines(slurp(fs::path(cut) / "runs.csv"));
  std::size_t interrupted = 0;
  for (const auto& row : statuses) interrupted += row.find(",interrupted,") != std::string::npos ? 1 : 0;
  CHECK(interrupted >= 4);  // most runs were stopped in the middle
  const auto last = run_cli("-q train " + kSmoke + flags + " --out " + cut + " --resume");
  INFO(last.err);
  REQUIRE(last.status == 0);
  otec::test::check_same_outputs(cut, dir.path() / "whole");

  const auto ev = run_cli("-q eval --checkpoints " + cut + "/checkpoints --out " + dir.file("ev"));
  INFO(ev.err);
  REQUIRE(ev.status == 0);
  std::set<std::string> final_rows, evaluated;
  const auto rewards = lines(slurp(dir.path() / "whole/rewards.csv"));
  for (const auto& row : rewards) {
    if (row.find(",T4,T") != std::string::npos) final_rows.insert(row);
  }
  const auto ev_rows = lines(slurp(dir.path() / "ev/rewards.csv"));
  evaluated.insert(ev_rows.begin() + 1, ev_rows.end());
  CHECK(final_rows.size() == kMethodCount * 4);
  CHECK(evaluated == final_rows);
}

TEST_CASE("every learner resumes within a task (experiment.checkpoint_every) to the same bytes",
          "[cli][methods][resume]") {
  TempDir dir;
  const std::string flags = " --methods " + kAllMethods + " --lambda 20 --seeds 3 --threads " +
                            std::to_string(kMethodCount) +
                            " --set experiment.timesteps_per_task=6000 --set network.hidden=[32,32]" +
                            kSmallSacMinibatch + " --set experiment.checkpoint_every=1500";
  const auto whole = run_cli("-q train " + kSmoke + flags + " --out " + dir.file("whole"));
  INFO(whole.err);
  REQUIRE(whole.status == 0);
  // No checkpoint within a task is left once its task has ended.
  CHECK_FALSE(fs::exists(dir.path() / "whole/checkpoints/sac_l0_s3" / otec::kWithinTaskCheckpointName));

  const std::string cut = dir.file("cut");
  const std::string marker = cut + "/.checkpoints.partial/sac_l0_s3/" + otec::kWithinTaskCheckpointName;
  const auto first = otec::test::interrupt_when("-q train " + kSmoke + flags + " --out " + cut, marker, "INT");
  INFO(first.err);
  REQUIRE(first.status == 130);
  // The interrupted command moved its checkpoints, the one within the task too, to OUT/checkpoints.
  const otec::Checkpoint within =
      otec::read_checkpoint(fs::path(cut) / "checkpoints/sac_l0_s3" / otec::kWithinTaskCheckpointName);
  CHECK(within.task_steps >= 1500);
  CHECK(within.learner == otec::LearnerKind::sac);
  const auto last = run_cli("-q train " + kSmoke + flags + " --out " + cut + " --resume");
  INFO(last.err);
  REQUIRE(last.status == 0);
  otec::test::check_same_outputs(cut, dir.path() / "whole");
}

TEST_CASE("single_task's row for task k is a fresh one-task run on T_k", "[cli][methods][single_task]") {
  TempDir dir;
  REQUIRE(run_cli("-q train " + kSmoke + " --methods single_task --seeds 2 --out " + dir.file("st")).status == 0);
  const auto rows = lines(slurp(dir.path() / "st/rewards.csv"));
  const auto curve = lines(slurp(dir.path() / "st/learning_curves.csv"));
  for (const char* task : {"T1", "T2", "T3", "T4"}) {
    INFO(task);
    const std::string one = dir.file(std::string("one_") + task);
    REQUIRE(run_cli("-q train " + kSmoke + " --methods ppo --seeds 2 --tasks " + task + " --out " + one).status == 0);
    // R on every regime: the same numbers, row by row.
    std::set<std::string> reference, single;
    for (const auto& row : lines(slurp(fs::path(one) / "rewards.csv"))) {
      if (row.rfind("ppo,0,2,", 0) == 0) reference.insert(row.substr(8));
    }
    for (const auto& row : rows) {
      if (row.rfind(std::string("single_task,0,2,") + task + ",", 0) == 0) single.insert(row.substr(16));
    }
    CHECK(reference.size() == 4);
    CHECK(single == reference);
    // The learning curve during task k: the same rewards (its steps continue the run's count).
    std::vector<std::string> ref_rewards, st_rewards;
    for (const auto& row : lines(slurp(fs::path(one) / "learning_curves.csv"))) {
      if (row.rfind("ppo,0,2,", 0) == 0) ref_rewards.push_back(row.substr(row.rfind(',', row.rfind(',') - 1)));
    }
    for (const auto& row : curve) {
      if (row.rfind(std::string("single_task,0,2,") + task + ",", 0) == 0)
        st_rewards.push_back(row.substr(row.rfind(',', row.rfind(',') - 1)));
    }
    CHECK(!ref_rewards.empty());
    CHECK(st_rewards == ref_rewards);
  }
  // No agent trained through every task, so summary.csv has no forgetting or S/P rows for it.
  std::set<std::string> metrics;
  for (const auto& row : lines(slurp(dir.path() / "st/summary.csv"))) {
    if (row.rfind("single_task,0,", 0) == 0) metrics.insert(row.substr(14, row.find(',', 14) - 14));
  }
  CHECK(metrics.count("A") == 1);
  CHECK(metrics.count("avg_reward") == 1);
  for (const char* absent : {"forgetting", "mean_forgetting", "S", "P", "J_SP", "avg_final"}) {
    INFO(absent);
    CHECK(metrics.count(absent) == 0);
  }
}

TEST_CASE("multitask trains K·N steps in rollouts over every regime in turn", "[cli][methods][multitask]") {
  TempDir dir;
  // smoke: N = 64 steps per task, n_steps 32: 2 rollouts per task, 8 in all, T1 T2 T3 T4 T1 T2 T3 T4.
  REQUIRE(run_cli("-q train " + kSmoke + " --methods multitask,ppo --seeds 2 --out " + dir.file("mt")).status == 0);
  std::vector<std::string> steps;
  for (const auto& row : lines(slurp(dir.path() / "mt/learning_curves.csv"))) {
    // method,lambda,seed,training_task,step,eval_task,avg_reward: one row per evaluation on T1.
    if (row.rfind("multitask,0,2,", 0) == 0 && row.find(",T1,", row.find(',', 14) + 1) != std::string::npos) {
      steps.push_back(row.substr(14, row.find(',', row.find(',', 14) + 1) - 14));
    }
  }
  CHECK(steps == std::vector<std::string>{"T1,32", "T1,64", "T2,96", "T2,128", "T3,160", "T3,192", "T4,224", "T4,256"});
  CHECK(lines(slurp(dir.path() / "mt/rewards.csv")).size() == 1 + 2 * 4 * 4);
  // Continuing one environment from rollout to rollout is what a sequential task does: with a
  // single regime, multitask is PPO on it.
  REQUIRE(
      run_cli("-q train " + kSmoke + " --methods multitask,ppo --seeds 2 --tasks T3 --out " + dir.file("one")).status ==
      0);
  std::set<std::string> ppo, multitask;
  for (const auto& row : lines(slurp(dir.path() / "one/learning_curves.csv"))) {
    if (row.rfind("ppo,0,2,", 0) == 0) ppo.insert(row.substr(8));
    if (row.rfind("multitask,0,2,", 0) == 0) multitask.insert(row.substr(14));
  }
  CHECK(ppo.size() == 2 * 4);
  CHECK(multitask == ppo);
}

TEST_CASE("forward transfer is computed against the single_task run of the same seed, and said when it is not",
          "[cli][methods][transfer]") {
  TempDir dir;
  const auto both = run_cli("train " + kSmoke + " --methods ppo,single_task --seeds 1,2 --out " + dir.file("both"));
  INFO(both.err);
  REQUIRE(both.status == 0);
  CHECK(both.err.find("forward transfer not computed") == std::string::npos);
  const auto tasks = lines(slurp(dir.path() / "both/task_metrics.csv"));
  REQUIRE(tasks.size() == 1 + 2 * 4);  // the sequential runs only: ppo × 2 seeds × 4 tasks
  for (const char* seed : {"1", "2"}) {
    // T1 trains from the same fresh agent as the reference's: AUC equal, FT exactly 0.
    const std::string t1 = std::string("ppo,0,") + seed + ",T1,";
    const auto row =
        std::find_if(tasks.begin(), tasks.end(), [&](const std::string& r) { return r.rfind(t1, 0) == 0; });
    REQUIRE(row != tasks.end());
    CHECK(row->substr(row->size() - 4) == ",0,0");
  }
  const auto continual = lines(slurp(dir.path() / "both/continual_metrics.csv"));
  CHECK(continual[1].substr(continual[1].size() - 12) == ",single_task");
  CHECK(continual.back().substr(continual.back().size() - 4) == ",n/a");
  CHECK(slurp(dir.path() / "both/summary.csv").find("ppo,0,mean_forward_transfer,,,") != std::string::npos);

  // The single-task runs in another shard: the merge finds them.
  const std::string flags = " --methods ppo,single_task --seeds 1,2 ";
  REQUIRE(run_cli("-q train " + kSmoke + flags + "--shard 1/2 --out " + dir.file("s1")).status == 0);
  const auto shard2 = run_cli("train " + kSmoke + flags + "--shard 2/2 --out " + dir.file("s2"));
  REQUIRE(shard2.status == 0);
  REQUIRE(run_cli("-q merge " + dir.file("merged") + " " + dir.file("s1") + " " + dir.file("s2")).status == 0);
  for (const char* file : otec::test::kResultFiles) {
    INFO(file);
    CHECK(slurp(dir.path() / "merged" / file) == slurp(dir.path() / "both" / file));
  }

  const auto alone = run_cli("train " + kSmoke + " --methods ppo --seeds 1 --out " + dir.file("alone"));
  REQUIRE(alone.status == 0);
  CHECK(alone.err.find("forward transfer not computed for seed 1: no single_task run of that seed") !=
        std::string::npos);
}

TEST_CASE("report's significance.csv: Welch's p of each learner against PPO from the CSVs, Holm-corrected",
          "[cli][report][stats]") {
  TempDir dir;
  const auto run = run_cli("-q train " + kSmoke + " --methods ppo,ppo_ewc,ppo_l2,ppo_si,single_task --seeds 1,2,3 " +
                           "--out " + dir.file("r"));
  INFO(run.err);
  REQUIRE(run.status == 0);
  REQUIRE(run_cli("-q report " + dir.file("r")).status == 0);
  // Recomputed here from continual_metrics.csv, the test's own Welch and Holm.
  const otec::CsvFile metrics = otec::CsvFile::read(dir.path() / "r/continual_metrics.csv");
  std::map<std::string, std::vector<double>> a_of;
  for (std::size_t r = 0; r < metrics.rows(); ++r) {
    a_of[metrics.text(r, metrics.column("method"))].push_back(metrics.number(r, metrics.column("A")));
  }
  const auto welch = [](const std::vector<double>& x, const std::vector<double>& y) {
    const auto moments = [](const std::vector<double>& v) {
      double mean = 0, var = 0;
      for (double e : v) mean += e / static_cast<double>(v.size());
      for (double e : v) var += (e - mean) * (e - mean) / static_cast<double>(v.size() - 1);
      return std::pair{mean, var / static_cast<double>(v.size())};
    };
    const auto [mx, vx] = moments(x);
    const auto [my, vy] = moments(y);
    const double t = (mx - my) / std::sqrt(vx + vy);
    const double dof = (vx + vy) * (vx + vy) / (vx * vx / 2.0 + vy * vy / 2.0);  // n − 1 = 2
    return otec::student_t_two_sided_p(t, dof);
  };
  const otec::CsvFile tests = otec::CsvFile::read(dir.path() / "r/significance.csv");
  std::vector<double> p, holm;
  for (std::size_t r = 0; r < tests.rows(); ++r) {
    if (tests.text(r, tests.column("family")) != "vs_ppo" || tests.text(r, tests.column("metric")) != "A") continue;
    const std::string method = tests.text(r, tests.column("method_a"));
    INFO(method);
    CHECK(tests.text(r, tests.column("method_b")) == "ppo");
    p.push_back(tests.number(r, tests.column("p")));
    holm.push_back(tests.number(r, tests.column("p_holm")));
    CHECK(p.back() == Approx(welch(a_of[method], a_of["ppo"])).epsilon(1e-12));
  }
  REQUIRE(p.size() == 3);  // the three learners beside PPO; single_task is a reference
  std::vector<std::size_t> order = {0, 1, 2};
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return p[i] < p[j]; });
  double running = 0;
  for (std::size_t rank = 0; rank < 3; ++rank) {
    running = std::max(running, std::min(1.0, static_cast<double>(3 - rank) * p[order[rank]]));
    CHECK(holm[order[rank]] == Approx(running).epsilon(1e-12));
  }
  const std::string report = slurp(dir.path() / "r/report.md");
  CHECK(report.find("### Ranking") != std::string::npos);
  CHECK(report.find("FT (of seed means, CW)") != std::string::npos);
}

TEST_CASE("configs/methods.yaml reproduces the committed results/methods byte for byte", "[paper][cli][methods]") {
  TempDir dir;
  const std::string config = std::string(OTEC_SOURCE_DIR) + "/configs/methods.yaml";
  const fs::path committed = std::string(OTEC_SOURCE_DIR) + "/results/methods";
  REQUIRE(run_cli("-q train " + config + " --out " + dir.file("methods")).status == 0);
  otec::test::check_against_committed(dir.path() / "methods", committed,
                                      {std::begin(otec::test::kResultFiles), std::end(otec::test::kResultFiles)},
                                      "regenerate with scripts/compare_methods.sh");
}

TEST_CASE("one SAC run of configs/sac_comparison.yaml reproduces its rows of the committed results/sac_comparison",
          "[paper][cli][methods][sac]") {
  TempDir dir;
  const std::string config = std::string(OTEC_SOURCE_DIR) + "/configs/sac_comparison.yaml";
  const fs::path committed = std::string(OTEC_SOURCE_DIR) + "/results/sac_comparison";
  REQUIRE(run_cli("-q train " + config + " --methods sac_ewc --seeds 42 --out " + dir.file("sac")).status == 0);
  for (const char* file : {"rewards.csv", "learning_curves.csv"}) {
    const std::vector<std::string> theirs = otec::test::run_rows(lines(slurp(committed / file)), "sac_ewc,30,42,");
    otec::test::check_rows_against_committed(
        lines(slurp(dir.path() / "sac" / file)), theirs,
        (committed / file).string() + " (regenerate with scripts/compare_learners.sh if a change is intended)");
  }
}
