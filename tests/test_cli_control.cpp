// Controlling the open-cycle plant: the update diagnostics (train_stats.csv), the tanh-squashed
// policy end to end, the classical controllers beside the learners, and `otec-crl control`
// reproducing eval's numbers from a regime's own samples.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "core/common/csv_reader.hpp"
#include "core/common/format.hpp"
#include "core/control/supervisory_control.hpp"
#include "core/env/plant_reference.hpp"
#include "core/experiment/checkpoint.hpp"
#include "core/experiment/config.hpp"
#include "core/experiment/protocol.hpp"
#include "core/experiment/setpoints.hpp"
#include "core/rl/gaussian.hpp"
#include "tests/cli_runner.hpp"
#include "tests/synthetic_netcdf.hpp"

using otec::test::LineProcess;
using otec::test::lines;
using otec::test::run_cli;
using otec::test::slurp;
using otec::test::TempDir;

namespace {

namespace fs = std::filesystem;
const std::string kSmoke = std::string(OTEC_SOURCE_DIR) + "/configs/smoke.yaml";
const std::string kOpenCycle = " --set env.plant=open_cycle ";

}  // namespace

TEST_CASE("train_stats.csv has one row per PPO update with SB3's diagnostics and experiment.train_stats turns it off",
          "[cli][train_stats]") {
  TempDir dir;
  const auto r = run_cli("-q train " + kSmoke + " --methods ppo,ppo_ewc --seeds 1 --out " + dir.file("t"));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const otec::CsvFile stats = otec::CsvFile::read(dir.path() / "t/train_stats.csv");
  CHECK(lines(slurp(dir.path() / "t/train_stats.csv")).front() ==
        "method,lambda,seed,task,step,policy_loss,value_loss,entropy,approx_kl,clip_fraction,explained_variance,"
        "grad_norm,penalty,log_std_0,log_std_1,log_std_2");
  // smoke: 64 steps per task in rollouts of 32, four tasks, two runs: 2 · 4 · 2 updates.
  REQUIRE(stats.rows() == 16);
  const std::size_t step = stats.column("step"), penalty = stats.column("penalty"), kl = stats.column("approx_kl");
  CHECK(stats.integer(0, step) == 32);
  CHECK(stats.integer(7, step) == 256);
  for (std::size_t row = 0; row < stats.rows(); ++row) {
    CHECK(stats.number(row, kl) >= 0.0);  // (r − 1) − log r ≥ 0
    const double clip = stats.number(row, stats.column("clip_fraction"));
    CHECK((clip >= 0.0 && clip <= 1.0));
    // PPO has no penalty; EWC's is 0 on its first task and positive after it.
    const bool ewc = stats.text(row, 0) == "ppo_ewc", first_task = stats.text(row, stats.column("task")) == "T1";
    if (!ewc || first_task) CHECK(stats.number(row, penalty) == 0.0);
    if (ewc && !first_task) CHECK(stats.number(row, penalty) > 0.0);
  }
  // The entropy of the Gaussian is Σ(½ + ½ log 2π + log σ), mean over the update's minibatches
  // (log σ moves within the update, so the last log σ gives it only approximately).
  const double log_std_sum = stats.number(15, stats.column("log_std_0")) + stats.number(15, stats.column("log_std_1")) +
                             stats.number(15, stats.column("log_std_2"));
  CHECK(stats.number(15, stats.column("entropy")) ==
        Approx(3 * (0.5 + otec::kHalfLogTwoPi) + log_std_sum).margin(0.01));
  // The last update's log σ is the checkpoint's, and diagnostics do not change training.
  const otec::Checkpoint c = otec::read_checkpoint(dir.path() / "t/checkpoints/ppo_ewc_l30_s1/after_T4.nc");
  const otec::ActorCritic<float> net(c.observation_size, c.network, c.action_size);
  for (int d = 0; d < 3; ++d) {
    CHECK(stats.number(15, stats.column("log_std_" + std::to_string(d))) ==
          static_cast<double>(c.parameters[net.log_std_offset() + d]));
  }
  const auto off = run_cli("-q train " + kSmoke + " --methods ppo --seeds 1 --set experiment.train_stats=false --out " +
                           dir.file("off"));
  REQUIRE(off.status == 0);
  CHECK_FALSE(fs::exists(dir.path() / "off/train_stats.csv"));
  std::string ppo_rows;
  for (const auto& l : lines(slurp(dir.path() / "t/rewards.csv"))) {
    if (l.rfind("method,", 0) == 0 || l.rfind("ppo,", 0) == 0) ppo_rows += l + "\n";
  }
  CHECK(slurp(dir.path() / "off/rewards.csv") == ppo_rows);
  // plot.py draws what exploration did.
  const auto plot = otec::test::run_shell("MPLBACKEND=Agg /usr/bin/python3 " + std::string(OTEC_SOURCE_DIR) +
                                          "/scripts/plot.py " + dir.file("t") + " --figures train_stats");
  INFO(plot.err);
  CHECK(plot.status == 0);
  CHECK(slurp(dir.path() / "t/train_stats.png").substr(1, 3) == "PNG");
  // The resolved config says so only when it is off.
  CHECK(slurp(dir.path() / "off/config.resolved.yaml").find("train_stats: false") != std::string::npos);
  CHECK(slurp(dir.path() / "t/config.resolved.yaml").find("train_stats") == std::string::npos);
}

TEST_CASE("the tanh-squashed policy trains, checkpoints and evaluates to the same numbers", "[cli][train_stats]") {
  TempDir dir;
  const std::string flags = kOpenCycle + "--set network.distribution=tanh_gaussian --methods ppo --seeds 1 ";
  const auto r = run_cli("-q train " + kSmoke + flags + "--out " + dir.file("t"));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const otec::Checkpoint c = otec::read_checkpoint(dir.path() / "t/checkpoints/ppo_l0_s1/after_T4.nc");
  CHECK(c.network.distribution == "tanh_gaussian");
  CHECK(c.history.updates.size() == 8);
  const auto ev = run_cli("-q eval --checkpoints " + dir.file("t/checkpoints") + " --out " + dir.file("ev"));
  INFO(ev.err);
  REQUIRE(ev.status == 0);
  std::string final_rows =
      "method,lambda,seed,trained_through,task,avg_reward,oracle_reward,random_reward,normalized\n";
  for (const auto& l : lines(slurp(dir.path() / "t/rewards.csv"))) {
    if (l.find(",T4,T") != std::string::npos) final_rows += l + "\n";
  }
  CHECK(slurp(dir.path() / "ev/rewards.csv") == final_rows);
  // The Gaussian's runs differ: the squashing is used.
  const auto g = run_cli("-q train " + kSmoke + kOpenCycle + "--methods ppo --seeds 1 --out " + dir.file("g"));
  REQUIRE(g.status == 0);
  CHECK(slurp(dir.path() / "g/rewards.csv") != slurp(dir.path() / "t/rewards.csv"));
  // A config with the other distribution cannot evaluate it.
  otec::test::expect_input_error(run_cli("-q eval --checkpoints " + dir.file("t/checkpoints") + " --config " + kSmoke +
                                         kOpenCycle + "--out " + dir.file("ev2")),
                                 "tanh_gaussian does not match the config's network");
}

TEST_CASE("the classical controllers learn nothing and the design point is the constant optimum at the mean",
          "[cli][controllers]") {
  TempDir dir;
  const auto r = run_cli("-q train " + kSmoke + kOpenCycle +
                         "--methods design_point,extremum_seeking,model_based --seeds 1,2 --out " + dir.file("c"));
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_FALSE(fs::exists(dir.path() / "c/checkpoints/design_point_l0_s1"));
  const otec::CsvFile plant = otec::CsvFile::read(dir.path() / "c/plant.csv");
  // Per (method, seed, task) the four evaluations after T1…T4 are equal: nothing is learned or forgotten.
  std::map<std::string, std::string> first;
  for (std::size_t row = 0; row < plant.rows(); ++row) {
    const std::string key = plant.text(row, 0) + "," + plant.text(row, 2) + "," + plant.text(row, 4);
    const std::string value = plant.text(row, plant.column("net_kw"));
    if (!first.count(key)) first[key] = value;
    CHECK(first[key] == value);
  }
  REQUIRE(first.size() == 3 * 2 * 4);
  // Only the model-based controller depends on the seed (its model's error signs).
  CHECK(first["design_point,1,T1"] == first["design_point,2,T1"]);
  CHECK(first["extremum_seeking,1,T2"] == first["extremum_seeking,2,T2"]);
  for (const auto& l : lines(slurp(dir.path() / "c/forgetting.csv"))) {
    if (l.rfind("method", 0) != 0) CHECK(l.substr(l.rfind(',') + 1) == "0");
  }
  // The design point is the optimum at the regime's mean train conditions, on every sample.
  const otec::Config config = otec::load_config(kSmoke, {"env.plant=open_cycle"});
  const otec::ExperimentData data = otec::prepare_experiment(config);
  const otec::RegimeSplit& train = data.train[1];
  double warm = 0, cold = 0;
  for (std::size_t t = 0; t < train.warm.size(); ++t) warm += train.warm[t], cold += train.cold[t];
  warm /= static_cast<double>(train.warm.size());
  cold /= static_cast<double>(train.cold.size());
  const otec::PlantControls u = otec::optimal_plant_controls(config.env.open_cycle, warm, cold, train.reward).controls;
  const Eigen::MatrixXf actions =
      otec::controller_actions("design_point", data.eval[1], train, config.env, config.controllers, 1);
  for (Eigen::Index t = 0; t < actions.cols(); ++t) {
    CHECK(actions(0, t) == Approx(2 * u.warm_flow - 1));
    CHECK(actions(2, t) == Approx(2 * u.cold_flow - 1));
  }
  CHECK(otec::format_double(otec::mean_plant_output(data.eval[1], actions, config.env)[0]) ==
        first["design_point,1,T2"]);
  // Extremum seeking moves one control per sample by controllers.esc_step.
  const Eigen::MatrixXf esc =
      otec::controller_actions("extremum_seeking", data.eval[1], train, config.env, config.controllers, 1);
  for (Eigen::Index t = 1; t < esc.cols(); ++t) {
    const Eigen::VectorXf step = (esc.col(t) - esc.col(t - 1)) / 2.0F;  // actions are 2u − 1
    CHECK((step.array().abs() > 1e-6F).count() <= 1);
    CHECK(step.cwiseAbs().maxCoeff() <= 0.02F + 1e-6F);
  }
  // The model's errors: ±10 % on each efficiency and the friction, capped at 1.
  const otec::PlantConfig model = otec::model_of_plant(config.env, 0.1, 1).open_cycle;
  CHECK(std::abs(model.turbine_efficiency / config.env.open_cycle.turbine_efficiency - 1.0) == Approx(0.1));
  CHECK(std::abs(model.friction_factor / config.env.open_cycle.friction_factor - 1.0) == Approx(0.1));
  // On the paper's plant they are refused.
  otec::test::expect_input_error(run_cli("-q train " + kSmoke + " --methods design_point --out " + dir.file("p")),
                                 "method design_point needs a physical plant: set env.plant to open_cycle");
}

TEST_CASE("control gives eval's plant numbers on a regime's own eval samples and names the row and column of a bad one",
          "[cli][control]") {
  TempDir dir;
  const auto r =
      run_cli("-q train " + kSmoke + kOpenCycle + "--methods ppo --seeds 1 --tasks T1,T2 --out " + dir.file("t"));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::string checkpoint = dir.file("t/checkpoints/ppo_l0_s1/after_T2.nc");
  // T2's eval samples as measurements: the window's features and the deep water.
  const otec::Config config = otec::load_config(kSmoke, {"env.plant=open_cycle"});
  const otec::ExperimentData data = otec::prepare_experiment(config);
  const otec::Regime& t2 = data.regimes[1];
  {
    std::ofstream in(dir.path() / "m.csv");
    // warm_c: the water at the plant's warm intake (20 m), below the SST the features describe.
    in << "time,sst_mean,sst_std,sst_min,sst_max,cold_c,warm_c\n";
    for (std::size_t i = 0; i < t2.eval.size(); ++i) {
      in << i;
      for (double v : t2.eval[i].raw) in << "," << otec::format_double(v);
      in << "," << otec::format_double(t2.eval[i].cold) << "," << otec::format_double(t2.eval[i].warm) << "\n";
    }
  }
  const auto c = run_cli("-q control --checkpoint " + checkpoint + " --input " + dir.file("m.csv") +
                         " --regime T2 --out " + dir.file("sp.csv"));
  INFO(c.err);
  REQUIRE(c.status == 0);
  const otec::CsvFile sp = otec::CsvFile::read(dir.path() / "sp.csv");
  REQUIRE(sp.rows() == t2.eval.size());
  double net = 0, reward = 0;
  for (std::size_t i = 0; i < sp.rows(); ++i) {
    net += sp.number(i, sp.column("net_kw"));
    reward += sp.number(i, sp.column("reward"));
    CHECK(sp.number(i, sp.column("warm_flow_m3s")) ==
          Approx(sp.number(i, sp.column("warm_flow")) * config.env.open_cycle.warm_flow_max));
  }
  const auto n = static_cast<double>(sp.rows());
  // eval's numbers for this checkpoint on T2 (train's R row after T2).
  const otec::CsvFile plant = otec::CsvFile::read(dir.path() / "t/plant.csv");
  const otec::CsvFile rewards = otec::CsvFile::read(dir.path() / "t/rewards.csv");
  bool found = false;
  for (std::size_t i = 0; i < plant.rows(); ++i) {
    if (plant.text(i, 3) == "T2" && plant.text(i, 4) == "T2") {
      found = true;
      CHECK(net / n == Approx(plant.number(i, plant.column("net_kw"))).epsilon(1e-12));
      CHECK(reward / n == Approx(rewards.number(i, rewards.column("avg_reward"))).epsilon(1e-12));
    }
  }
  CHECK(found);
  // A single warm-water series: the window of one cell, its features over the rows.
  {
    std::ofstream in(dir.path() / "w.csv");
    in << "warm_c,cold_c\n27.5,4.4\n26.0,4.5\n";
  }
  const auto w = run_cli("-q control --checkpoint " + checkpoint + " --input " + dir.file("w.csv"));
  REQUIRE(w.status == 0);
  CHECK(lines(w.out).size() == 3);
  // The stream gives the file's bytes (each row's setpoint is its own: one chain per column).
  {
    LineProcess stream("-q control --checkpoint " + checkpoint + " --regime T2 --input -");
    for (const std::string& line : lines(slurp(dir.path() / "m.csv"))) stream.send(line);
    REQUIRE(stream.finish() == 0);
    CHECK(stream.rest() == slurp(dir.path() / "sp.csv"));
  }
  otec::test::expect_input_error(
      run_cli("-q control --checkpoint " + checkpoint + " --input " + dir.file("m.csv") + " --regime T9"),
      "--regime T9: not a regime of the checkpoint");
  otec::test::expect_input_error(
      run_cli("-q control --checkpoint " + dir.file("nothing.nc") + " --input " + dir.file("m.csv")), "nothing.nc");
  CHECK_FALSE(fs::exists(dir.path() / "nothing.csv"));
}

namespace {

// The CSV row of `text` whose first field is `row`, as fields.
std::vector<std::string> row_fields(const std::string& text, const std::string& row) {
  for (const std::string& line : lines(text)) {
    if (line.rfind(row + ",", 0) == 0) return otec::csv_fields(line, "output");
  }
  return {};
}

}  // namespace

TEST_CASE("control holds the setpoint over missing and implausible readings, flags the row and windows used readings",
          "[cli][control]") {
  TempDir dir;
  const auto r =
      run_cli("-q train " + kSmoke + kOpenCycle +
              "--set features.window.time_steps=3 --methods ppo --seeds 1 --tasks T1 --out " + dir.file("t"));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::string control = "-q control --checkpoint " + dir.file("t/checkpoints/ppo_l0_s1/after_T1.nc");
  // Eight hours of readings, the last one's line `last`.
  const auto write_gaps = [&dir](const std::string& last) {
    std::ofstream(dir.path() / "gaps.csv")
        << "time,warm_c,cold_c\nh1,27.0,4.4\nh2,27.2,4.4\nh3,,4.4\nh4,27.6,4.4\nh5,27.4,nan\nh6,45,4.4\n"
           "h7,27.5,-9\n"
        << last << "\n";
  };
  write_gaps("h8,27.1,4.5,1");
  const auto c = run_cli(control + " --input " + dir.file("gaps.csv"));
  INFO(c.err);
  REQUIRE(c.status == 0);
  // A line of the wrong width is one more bad reading, in a file as on a stream.
  CHECK(row_fields(c.out, "8").back() == "4 fields, the header has 3");
  write_gaps("h8,27.1,4.5");
  const auto g = run_cli(control + " --input " + dir.file("gaps.csv"));
  INFO(g.err);
  REQUIRE(g.status == 0);
  const auto out = lines(g.out);
  REQUIRE(out.size() == 9);  // one row per input row
  const otec::CsvFile sp = otec::CsvFile::parse(g.out, "out");
  const std::vector<std::string> status = {"none", "none", "none", "ok", "held", "held", "held", "ok"};
  const std::vector<std::string> reason = {"window: 1 of 3 readings",
                                           "window: 2 of 3 readings",
                                           "warm_c missing",
                                           "",
                                           "cold_c 'nan' is not a number",
                                           "warm_c 45 outside [-2, 40]",
                                           "cold_c -9 outside [-2, 30]",
                                           ""};
  for (std::size_t i = 0; i < status.size(); ++i) {
    CHECK(sp.text(i, sp.column("time")) == "h" + std::to_string(i + 1));
    CHECK(sp.text(i, sp.column("status")) == status[i]);
    CHECK(sp.text(i, sp.column("reason")) == reason[i]);
    // Held rows keep the controls in force and leave the model's prediction blank.
    if (status[i] == "held") {
      CHECK(sp.text(i, sp.column("warm_flow")) == sp.text(3, sp.column("warm_flow")));
      CHECK(sp.text(i, sp.column("cold_flow")) == sp.text(3, sp.column("cold_flow")));
      CHECK(sp.text(i, sp.column("net_kw")).empty());
    }
    if (status[i] == "none") CHECK(sp.text(i, sp.column("warm_flow")).empty());
  }
  // Row 4's window is the used readings 27.0, 27.2, 27.6 (h3's gap skipped) and row 8's
  // 27.2, 27.6, 27.1: the same setpoints as those windows' features given directly.
  {
    std::ofstream in(dir.path() / "features.csv");
    const auto features = [&](const std::vector<double>& w, double cold) {
      const otec::Measurement m = otec::point_windows(w, {cold, cold, cold}, 3).front();
      in << otec::format_double(m.sst[0]) << "," << otec::format_double(m.sst[1]) << ","
         << otec::format_double(m.sst[2]) << "," << otec::format_double(m.sst[3]) << "," << cold << "\n";
    };
    in << "sst_mean,sst_std,sst_min,sst_max,cold_c\n";
    features({27.0, 27.2, 27.6}, 4.4);
    features({27.2, 27.6, 27.1}, 4.5);
  }
  const auto f = run_cli(control + " --input " + dir.file("features.csv"));
  REQUIRE(f.status == 0);
  const auto by_features = lines(f.out);
  REQUIRE(by_features.size() == 3);
  const auto strip = [](const std::string& line) { return line.substr(line.find(",ok,")); };
  CHECK(strip(out[4]) == strip(by_features[1]));
  CHECK(strip(out[8]) == strip(by_features[2]));
  // The plausible ranges are flags; a bad one is a usage error naming it.
  const auto narrow = run_cli(control + " --warm-range 27.3,30 --input " + dir.file("gaps.csv"));
  REQUIRE(narrow.status == 0);
  CHECK(row_fields(narrow.out, "1").back() == "warm_c 27.0 outside [27.3, 30]");
  otec::test::expect_input_error(run_cli(control + " --warm-range 30,20 --input " + dir.file("gaps.csv")),
                                 "--warm-range 30,20: expected two numbers LO,HI");
  otec::test::expect_input_error(run_cli(control + " --cold-range 4 --input " + dir.file("gaps.csv")),
                                 "--cold-range 4:");
  otec::test::expect_input_error(run_cli(control + " --input - --out " + dir.file("x.csv")),
                                 "with --input - the setpoints stream to standard output");
  CHECK_FALSE(fs::exists(dir.path() / "x.csv"));
}

TEST_CASE("control --input - answers each line before it reads the next, and survives lines it cannot read",
          "[cli][control]") {
  TempDir dir;
  const auto r =
      run_cli("-q train " + kSmoke + kOpenCycle + "--methods ppo --seeds 1 --tasks T1 --out " + dir.file("t"));
  REQUIRE(r.status == 0);
  const std::string checkpoint = dir.file("t/checkpoints/ppo_l0_s1/after_T1.nc");
  LineProcess stream("-q control --checkpoint " + checkpoint + " --input -");
  stream.send("time,warm_c,cold_c");
  const std::string header = stream.receive();
  CHECK(header.rfind("row,time,status,warm_flow,flash_depth,cold_flow,net_kw,", 0) == 0);
  CHECK(header.substr(header.size() - 14) == ",reward,reason");
  // The process is still waiting for input: each answer arrives before the next line is sent.
  stream.send("t1,27.5,4.4");
  const auto first = otec::csv_fields(stream.receive(), "line");
  REQUIRE(first.size() > 4);
  CHECK(first[0] == "1");
  CHECK(first[2] == "ok");
  stream.send("t2,\"27.5,4.4");
  CHECK(otec::csv_fields(stream.receive(), "line").back() == "not a CSV line");
  stream.send("t3,27.5");
  const auto third = otec::csv_fields(stream.receive(), "line");
  CHECK(third[2] == "held");
  CHECK(third[3] == first[3]);
  CHECK(third.back() == "2 fields, the header has 3");
  stream.send("");
  CHECK(otec::csv_fields(stream.receive(), "line")[2] == "held");
  REQUIRE(stream.finish() == 0);
  CHECK(stream.rest().empty());
  // An empty stream has no header: a usage error.
  otec::test::expect_input_error(run_cli("-q control --checkpoint " + checkpoint + " --input - < /dev/null"),
                                 "standard input: empty, expected a CSV header");
}
