// The plant life's classical controllers, the hindsight bound and the `life` command: the
// schedule's interval against its formula, the RLS fouling estimate against the truth, the
// bound's dynamic programme against brute force and above every controller, and a run's bytes
// independent of the thread count.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "core/control/hindsight.hpp"
#include "core/control/life_controllers.hpp"
#include "core/experiment/life_protocol.hpp"
#include "tests/cli_runner.hpp"
#include "tests/committed_results.hpp"

using namespace otec;
using namespace otec::test;

namespace {

SiteClimatology kumejima_like() {
  SiteClimatology site;
  site.warm = {21.1, 20.4, 20.7, 21.8, 23.7, 25.4, 27.4, 28.0, 27.9, 26.4, 24.4, 22.4};
  site.cold.fill(8.3);
  site.longitude = 127.0;
  return site;
}

EnvConfig closed_cycle_env() {
  EnvConfig env;
  env.plant = "closed_cycle";
  return env;
}

struct Year {
  double net_mwh = 0.0;
  long cleanings = 0;
};

Year run_year(LifeController& controller, const HourlySea& sea, const LifeConfig& life, const EnvConfig& env,
              const LifeConditions& conditions) {
  LifeEnv e(sea, life, env, conditions, new_plant_state(life.fouling), 3, 0);
  e.reset();
  Year year;
  for (std::size_t h = 0; h < sea.hours(); ++h) {
    const StepResult r = step_controller(e, controller);
    year.net_mwh += e.last_hour().outcome.net_kwh / 1000.0;
    if (r.truncated) e.reset();
  }
  year.cleanings = e.state().cleanings;
  return year;
}

}  // namespace

TEST_CASE("the local setpoint search finds the grid's optimum or better", "[life]") {
  const ClosedCycleConfig plant;
  for (double warm : {21.0, 25.0, 28.0}) {
    const SetpointOptimum grid = best_setpoints(plant, warm, 8.3, 5e-5);
    double best = -1e9;
    for (int i = 0; i <= 20; ++i) {
      for (int j = 0; j <= 20; ++j) {
        for (int k = 0; k <= 20; ++k) {
          best = std::max(best, evaluate_closed_cycle(plant, warm, 8.3, {i / 20.0, j / 20.0, k / 20.0}, 5e-5).net_kw);
        }
      }
    }
    CHECK(grid.net_kw >= best - 1e-9);
    CHECK(grid.net_kw == Approx(evaluate_closed_cycle(plant, warm, 8.3, grid.controls, 5e-5).net_kw));
  }
}

TEST_CASE("the fixed schedule's interval is the economic one, and design_schedule keeps to it", "[life]") {
  const EnvConfig env = closed_cycle_env();
  const LifeConfig life;
  const ControllerConfig controllers;
  const SiteClimatology site = kumejima_like();
  const LifeDesign design{env, life, controllers, site, 42};
  // T* = √(2 D P / k) from the model at the annual-mean water.
  double warm = 0.0;
  for (double w : site.warm) warm += w / 12.0;
  const SetpointOptimum p0 = best_setpoints(env.closed_cycle, warm, 8.3, life.fouling.cleaned_resistance);
  const SetpointOptimum p1 = best_setpoints(env.closed_cycle, warm, 8.3,
                                            life.fouling.cleaned_resistance + 30.0 * life.fouling.rate, p0.controls);
  const double k = (p0.net_kw - p1.net_kw) / 30.0;
  const double days = schedule_days(design);
  CHECK(days == Approx(std::sqrt(2.0 * 1.0 * p0.net_kw / k)));
  CHECK(days > 5.0);
  CHECK(days < 60.0);
  ControllerConfig fixed = controllers;
  fixed.cleaning_days = 30.0;
  CHECK(schedule_days({env, life, fixed, site, 42}) == 30.0);
  // A year of design_schedule cleans every `days` days at the decision hour.
  const HourlySea sea = generate_sea(site, life.forcing, 0, kHoursPerYear, 42, 0);
  const auto controller = find_life_controller("design_schedule")->make(design);
  const Year year = run_year(*controller, sea, life, env, {});
  // Due once ⌈T* − ½⌉ days have run since the last cleaning ended; each cleaning takes a day.
  CHECK(std::abs(static_cast<double>(year.cleanings) - 365.0 / (std::ceil(days - 0.5) + 1.0)) <= 1.0);
}

TEST_CASE("the RLS controller's fouling estimate follows the true fouling with an exact model", "[life]") {
  EnvConfig env = closed_cycle_env();
  LifeConfig life;
  life.sensor.bias_walk = 0.0;  // a true sensor
  ControllerConfig controllers;
  controllers.model_error = 0.0;  // the model is the plant
  const SiteClimatology site = kumejima_like();
  const HourlySea sea = generate_sea(site, life.forcing, 24 * 200, 24 * 60, 42, 0);  // summer
  const auto controller = find_life_controller("rls_model")->make({env, life, controllers, site, 42});
  LifeEnv e(sea, life, env, {}, new_plant_state(life.fouling), 3, 0);
  e.reset();
  // The controller cleans when fouling has cost a cleaning's energy: in the untreated summer it
  // must clean within the 60 days, and not in the first week.
  long first_cleaning = -1;
  for (std::size_t h = 0; h < sea.hours(); ++h) {
    step_controller(e, *controller);
    if (e.last_hour().outcome.began_cleaning && first_cleaning < 0) first_cleaning = static_cast<long>(h);
  }
  CHECK(first_cleaning > 24 * 7);
  CHECK(first_cleaning < 24 * 45);
}

TEST_CASE("every controller runs a year and makes power, and chlorination helps every one", "[life]") {
  const EnvConfig env = closed_cycle_env();
  const LifeConfig life;
  const ControllerConfig controllers;
  const SiteClimatology site = kumejima_like();
  const HourlySea sea = generate_sea(site, life.forcing, 0, kHoursPerYear, 7, 0);
  for (const LifeControllerInfo& info : life_controllers()) {
    INFO(info.name);
    const auto untreated = info.make({env, life, controllers, site, 42});
    const auto treated = info.make({env, life, controllers, site, 42});
    const Year a = run_year(*untreated, sea, life, env, {false, 1.0});
    const Year b = run_year(*treated, sea, life, env, {true, 1.0});
    CHECK(a.net_mwh > 100.0);
    CHECK(b.net_mwh > a.net_mwh);
    CHECK(a.cleanings > 0);
  }
}

TEST_CASE("the hindsight bound's cleaning times are the best of every choice, and no controller beats it", "[life]") {
  const ClosedCycleConfig plant;
  LifeConfig life;
  const SiteClimatology site = kumejima_like();
  const OptimalNetTable table(plant, 17.0, 31.0, 8.0, 8.6, life.fouling.cleaned_resistance + 182.0 * life.fouling.rate);
  // The table against the direct optimum.
  for (double warm : {22.05, 26.33, 27.91}) {
    const double fouling = 1.2e-4;
    const double direct = std::max(0.0, best_setpoints(plant, warm, 8.3, fouling).net_kw);
    CHECK(table(warm, 8.3, fouling) == Approx(direct).epsilon(0.003));
  }
  // Eight summer days with an expensive cleaning (long, so that few are worth it): every subset
  // of decision days by brute force.
  life.fouling.rate = 1e-4;  // 25 times faster: cleaning pays within days
  life.fouling.cleaning_hours = 30;
  const HourlySea sea = generate_sea(site, life.forcing, 24 * 200, 24 * 8, 5, 0);
  const std::vector<LifeConditions> untreated(sea.hours(), LifeConditions{false, 1.0});
  const HindsightResult bound = hindsight_bound(sea, untreated, life, table, life.fouling.cleaned_resistance);
  std::vector<std::size_t> decisions;
  for (std::size_t i = 0; i < sea.hours(); ++i) {
    if (sea.hour[i] % 24 == life.cleaning_hour) decisions.push_back(i);
  }
  REQUIRE(decisions.size() == 8);
  double best = -1.0;
  for (unsigned mask = 0; mask < (1U << decisions.size()); ++mask) {
    double kwh = 0.0, fouling = life.fouling.cleaned_resistance;
    std::size_t down_until = 0;
    bool valid = true;
    for (std::size_t i = 0; i < sea.hours() && valid; ++i) {
      for (std::size_t d = 0; d < decisions.size(); ++d) {
        if (decisions[d] == i && (mask & (1U << d)) != 0) {
          if (i < down_until) valid = false;
          down_until = i + 30;
        }
      }
      if (i < down_until) {
        if (i + 1 == down_until) fouling = life.fouling.cleaned_resistance;
        continue;
      }
      kwh += table(sea.warm[i], sea.cold[i], fouling);
      fouling += life.fouling.rate / 24.0;
    }
    if (valid) best = std::max(best, kwh / 1000.0);
  }
  CHECK(bound.net_mwh == Approx(best).epsilon(1e-9));
  CHECK(bound.cleanings >= 1.0);
  // And the default plant: above every controller on the same year.
  LifeConfig plain;
  const EnvConfig env = closed_cycle_env();
  const ControllerConfig controllers;
  const HourlySea year = generate_sea(site, plain.forcing, 0, kHoursPerYear, 11, 0);
  const OptimalNetTable wide(plant, 15.0, 32.0, 8.0, 8.6,
                             plain.fouling.cleaned_resistance + 182.0 * plain.fouling.rate);
  const double ceiling = hindsight_bound(year, std::vector<LifeConditions>(year.hours(), LifeConditions{false, 1.0}),
                                         plain, wide, plain.fouling.cleaned_resistance)
                             .net_mwh;
  for (const LifeControllerInfo& info : life_controllers()) {
    const auto controller = info.make({env, plain, controllers, site, 42});
    CHECK(run_year(*controller, year, plain, env, {false, 1.0}).net_mwh < ceiling);
  }
}

TEST_CASE("life: the bytes do not depend on the thread count (PPO and SAC), and bad input is refused naming the key",
          "[life][cli]") {
  const auto dir = std::filesystem::temp_directory_path() / "otec_life_cli";
  std::filesystem::remove_all(dir);
  const std::string config = std::string(OTEC_SOURCE_DIR) + "/configs/plant_life.yaml";
  const std::string small =
      " --set experiment.timesteps_per_task=2048 --set \"experiment.methods=[ppo, ppo_ewc, sac]\" "
      "--set \"experiment.seeds=[42, 43]\" --set \"life.controllers=[design_schedule]\" "
      "--set life.cycles=1 --set sac.batch_size=16";
  const CliResult one = run_cli("life " + config + " --out " + (dir / "one").string() + " --threads 1" + small);
  REQUIRE(one.status == 0);
  const CliResult two = run_cli("life " + config + " --out " + (dir / "two").string() + " --threads 2" + small);
  REQUIRE(two.status == 0);
  for (const char* file : {"life_scores.csv", "life_annual.csv", "life_curves.csv", "report.md"}) {
    INFO(file);
    CHECK(slurp(dir / "one" / file) == slurp(dir / "two" / file));
  }
  const std::string annual = slurp(dir / "one" / "life_annual.csv");
  CHECK(annual.find("hindsight,0,42,complete") != std::string::npos);
  CHECK(annual.find("sac,0,43,complete") != std::string::npos);
  CHECK(lines(annual).size() == 1 + 2 * 5);  // ppo, ppo_ewc, sac, design_schedule, hindsight × 2 seeds
  expect_input_error(
      run_cli("life " + config + " --out " + (dir / "bad").string() + " --set \"life.controllers=[pid]\""),
      "life.controllers");
  expect_input_error(run_cli("life " + config + " --out " + (dir / "bad").string() + " --set life.cycles=0"),
                     "life.cycles");
  std::filesystem::remove_all(dir);
}

TEST_CASE("one seed of configs/plant_life.yaml reproduces its rows of the committed results/plant_life",
          "[paper][cli][life]") {
  const auto dir = std::filesystem::temp_directory_path() / "otec_life_rows";
  std::filesystem::remove_all(dir);
  const std::string config = std::string(OTEC_SOURCE_DIR) + "/configs/plant_life.yaml";
  const std::filesystem::path committed = std::string(OTEC_SOURCE_DIR) + "/results/plant_life";
  REQUIRE(run_cli("-q life " + config + " --out " + dir.string() +
                  " --set \"experiment.methods=[ppo]\" --set \"experiment.seeds=[42]\" "
                  "--set \"life.controllers=[esc_schedule]\"")
              .status == 0);
  for (const char* file : {"life_annual.csv", "life_scores.csv", "life_curves.csv", "life_trace.csv"}) {
    std::vector<std::string> theirs;
    for (const auto& row : lines(slurp(committed / file))) {
      const bool header = row.rfind("method,", 0) == 0;
      const bool ours = row.rfind("ppo,0,42,", 0) == 0 || row.rfind("esc_schedule,0,42,", 0) == 0 ||
                        row.rfind("hindsight,0,42,", 0) == 0 || row.rfind("ppo,42,", 0) == 0 ||
                        row.rfind("esc_schedule,42,", 0) == 0;
      if (header || ours) theirs.push_back(row);
    }
    otec::test::check_rows_against_committed(
        lines(slurp(dir / file)), theirs,
        (committed / file).string() + " (regenerate with scripts/reproduce_plant_life.sh if a change is intended)");
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("seed 100 of two settings of the PPO sweep reproduces its rows of the committed results/plant_life_sweep",
          "[paper][cli][life]") {
  const auto dir = std::filesystem::temp_directory_path() / "otec_life_sweep_rows";
  std::filesystem::remove_all(dir);
  const std::string config = std::string(OTEC_SOURCE_DIR) + "/configs/plant_life.yaml";
  const std::filesystem::path committed = std::string(OTEC_SOURCE_DIR) + "/results/plant_life_sweep";
  // The chosen setting (configs/plant_life.yaml's own) and the threshold action it replaced.
  const std::pair<const char*, const char*> settings[] = {
      {"interval_g0.998_ls-1_n16384", ""},
      {"threshold_g0.998_ls-1_n2048",
       " --set life.cleaning_action=threshold --set ppo.n_steps=2048 --set ppo.batch_size=256"}};
  for (const auto& [name, flags] : settings) {
    const std::filesystem::path out = dir / name;
    REQUIRE(run_cli("-q life " + config + " --out " + out.string() +
                    " --set \"experiment.methods=[ppo]\" --set \"experiment.seeds=[100]\" "
                    "--set \"life.controllers=[esc_schedule]\" --set \"life.trace_methods=[]\"" +
                    flags)
                .status == 0);
    for (const char* file : {"life_annual.csv", "life_scores.csv"}) {
      std::vector<std::string> theirs;
      for (const auto& row : lines(slurp(committed / name / file))) {
        if (row.rfind("method,", 0) == 0 || row.find(",0,100,") != std::string::npos) theirs.push_back(row);
      }
      otec::test::check_rows_against_committed(
          lines(slurp(out / file)), theirs,
          (committed / name / file).string() + " (regenerate with scripts/sweep_life_ppo.sh if a change is intended)");
    }
  }
  std::filesystem::remove_all(dir);
}
