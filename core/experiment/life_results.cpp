#include "core/experiment/life_results.hpp"

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "core/common/csv.hpp"
#include "core/control/life_controllers.hpp"
#include "core/experiment/method_table.hpp"
#include "core/experiment/sweep.hpp"

namespace otec {

std::vector<RunSpec> life_run_matrix(const Config& config) {
  std::vector<RunSpec> specs;
  // Each learner in every task order; the references (a fresh agent per task, or all tasks at
  // once), the controllers and the bound learn nothing from the order, so one serves them.
  const int orders = std::max<int>(1, static_cast<int>(config.life.orders.size()));
  for (const RunSpec& spec : run_matrix(config)) {
    const bool learns_in_order = method_info(spec.method).kind == MethodKind::learner;
    for (int order = 0; order < (learns_in_order ? orders : 1); ++order) {
      RunSpec in_order = spec;
      in_order.order = order;
      specs.push_back(in_order);
    }
  }
  for (const std::string& controller : config.life.controllers) {
    for (int seed : config.experiment.seeds) specs.push_back({controller, 0.0, seed});
  }
  for (int seed : config.experiment.seeds) specs.push_back({kHindsight, 0.0, seed});
  return specs;
}

std::vector<LifeRun> run_life_matrix(const Config& config, const LifeData& data, const std::vector<RunSpec>& specs,
                                     int threads, const std::function<void(const LifeRun&)>& done) {
  std::vector<LifeRun> runs(specs.size());
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex mutex;
  const auto worker = [&] {
    for (std::size_t i = next++; i < specs.size(); i = next++) {
      try {
        if (specs[i].method == kHindsight) {
          runs[i] = run_hindsight(config, data, specs[i].seed);
        } else {
          const std::unique_ptr<MethodHooks> hooks =
              find_life_controller(specs[i].method) != nullptr ? nullptr : make_method_hooks(specs[i], config);
          runs[i] = run_life(config, data, specs[i], hooks.get());
        }
        const std::lock_guard<std::mutex> lock(mutex);
        if (done) done(runs[i]);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        next = specs.size();
      }
    }
  };
  std::vector<std::thread> pool;
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(specs.size())));
  for (int t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return runs;
}

namespace {

const std::vector<std::string> kScoreColumns = {"hours",      "net_mwh",   "gross_mwh",    "down_hours",
                                                "trip_hours", "cleanings", "availability", "reward"};

void add_score(CsvRow& row, const LifeScore& s) {
  row.add(s.hours).add(s.net_mwh).add(s.gross_mwh).add(s.down_hours).add(s.trip_hours).add(s.cleanings);
  row.add(s.availability()).add(s.reward);
}

std::vector<std::string> columns(std::vector<std::string> head, const std::vector<std::string>& tail) {
  head.insert(head.end(), tail.begin(), tail.end());
  return head;
}

// method, lambda, seed and, with life.orders, the order's name.
std::vector<std::string> run_columns(const LifeData& data, const std::vector<std::string>& tail) {
  std::vector<std::string> head = {"method", "lambda", "seed"};
  if (!data.order_names.empty()) head.emplace_back("order");
  return columns(head, tail);
}

void add_run(CsvRow& row, const LifeRun& run, const LifeData& data) {
  row.add(run.spec.method).add(run.spec.lambda).add(run.spec.seed);
  if (!data.order_names.empty()) row.add(data.order_names.at(static_cast<std::size_t>(run.spec.order)));
}

}  // namespace

std::string life_scores_csv(const std::vector<LifeRun>& runs, const LifeData& data) {
  CsvTable table(run_columns(data, columns({"position", "trained", "task"}, kScoreColumns)));
  for (const LifeRun& run : runs) {
    for (std::size_t j = 0; j < run.scores.size(); ++j) {
      for (std::size_t k = 0; k < run.scores[j].size(); ++k) {
        CsvRow row;
        add_run(row, run, data);
        row.add(j + 1).add(data.names[run.tasks[j]]).add(data.names[k]);
        add_score(row, run.scores[j][k]);
        table.add(row);
      }
    }
  }
  return table.text();
}

std::string life_annual_csv(const std::vector<LifeRun>& runs, const LifeData& data) {
  CsvTable table(run_columns(data, columns({"status"}, kScoreColumns)));
  for (const LifeRun& run : runs) {
    CsvRow row;
    add_run(row, run, data);
    row.add(run_status_name(run.status));
    add_score(row, run.annual);
    table.add(row);
  }
  return table.text();
}

std::string life_curves_csv(const std::vector<LifeRun>& runs, const LifeData& data) {
  CsvTable table(run_columns(data, {"position", "task", "step", "net_mwh"}));
  for (const LifeRun& run : runs) {
    for (const LifeCurvePoint& p : run.curve) {
      CsvRow row;
      add_run(row, run, data);
      row.add(p.position + 1)
          .add(data.names[run.tasks[p.position]])
          .add(static_cast<std::size_t>(p.step))
          .add(p.net_mwh);
      table.add(row);
    }
  }
  return table.text();
}

std::string life_runs_csv(const std::vector<LifeRun>& runs, const LifeData& data) {
  CsvTable table(run_columns(data, {"status", "steps", "consolidations", "error"}));
  for (const LifeRun& run : runs) {
    CsvRow row;
    add_run(row, run, data);
    row.add(run_status_name(run.status)).add(static_cast<std::size_t>(run.run_steps)).add(run.consolidations.size());
    row.add(run.error);
    table.add(row);
  }
  return table.text();
}

std::string life_tasks_csv(const std::vector<LifeTaskRow>& rows, const LifeData& data) {
  CsvTable table({"task", "site", "lat", "lon", "rating_kw", "cold_intake_depth", "cold_pipe_length", "seed", "split",
                  "hours", "warm_c", "cold_c", "bound_net_mwh"});
  for (const LifeTaskRow& r : rows) {
    const LifeSite& site = data.site(r.task);
    const SiteConfig& box = site.life.site;
    const ClosedCycleConfig& plant = site.env.closed_cycle;
    CsvRow row;
    row.add(data.names[r.task]).add(site.name).add((box.lat.front() + box.lat.back()) / 2.0);
    row.add((box.lon.front() + box.lon.back()) / 2.0).add(plant.turbine_rating_kw).add(plant.cold_intake_depth);
    row.add(plant.cold_pipe_length).add(r.seed).add(r.split);
    row.add(r.hours).add(r.warm).add(r.cold).add(r.bound_net_mwh);
    table.add(row);
  }
  return table.text();
}

std::string life_trace_csv(const std::vector<LifeRun>& runs) {
  CsvTable table({"method", "seed", "hour", "warm_c", "measured_warm_c", "cold_c", "fouling", "sensor_bias",
                  "warm_flow", "cold_flow", "evaporator_pressure", "down", "began_cleaning", "tripped", "gross_kw",
                  "net_kw"});
  for (const LifeRun& run : runs) {
    for (const LifeTraceRow& t : run.trace) {
      CsvRow row;
      row.add(run.spec.method).add(run.spec.seed).add(static_cast<std::size_t>(t.hour));
      row.add(t.warm).add(t.measured_warm).add(t.cold).add(t.fouling).add(t.sensor_bias);
      row.add(t.controls.warm_flow).add(t.controls.cold_flow).add(t.controls.evaporator_pressure);
      row.add(t.down ? 1 : 0).add(t.began_cleaning ? 1 : 0).add(t.tripped ? 1 : 0).add(t.gross_kw).add(t.net_kw);
      table.add(row);
    }
  }
  return table.text();
}

}  // namespace otec
