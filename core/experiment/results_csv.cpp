#include "core/experiment/results_csv.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/common/csv.hpp"
#include "core/common/format.hpp"
#include "core/common/text_table.hpp"
#include "core/experiment/checkpoint.hpp"
#include "core/experiment/continual_metrics.hpp"
#include "core/experiment/method_table.hpp"
#include "core/experiment/metrics.hpp"
#include "core/experiment/stream_metrics.hpp"

namespace otec {

const char* const kRewardsHeader =
    "method,lambda,seed,trained_through,task,avg_reward,oracle_reward,random_reward,normalized\n";

namespace {

CsvRow run_columns(const RunSpec& spec) {
  CsvRow row;
  row.add(spec.method).add(spec.lambda).add(spec.seed);
  return row;
}

// Under `cyclic` (data.protocol.passes > 1) a task position j names its cycle in a `cycle` column,
// placed before `column`; otherwise the columns are the sequential protocol's.
std::vector<std::string> with_cycle(std::vector<std::string> columns, const std::string& column,
                                    const ExperimentData& data) {
  if (data.protocol.passes > 1) columns.insert(std::find(columns.begin(), columns.end(), column), "cycle");
  return columns;
}

CsvRow& add_cycle(CsvRow& row, const RunResult& run, std::size_t j, const ExperimentData& data) {
  if (data.protocol.passes > 1) row.add(cycle_of(j, run.tasks.size(), data.protocol.passes));
  return row;
}

// Runs grouped by (method, λ) in run-matrix order; each group's runs are its seeds.
std::vector<std::vector<const RunResult*>> by_method(const std::vector<RunResult>& runs) {
  std::vector<std::vector<const RunResult*>> groups;
  for (const auto& run : runs) {
    if (groups.empty() || groups.back().front()->spec.method != run.spec.method ||
        groups.back().front()->spec.lambda != run.spec.lambda) {
      groups.emplace_back();
    }
    groups.back().push_back(&run);
  }
  return groups;
}

std::string method_label(const RunSpec& spec) {
  const std::string& display = method_info(spec.method).display;
  return has_strength(spec.method) ? display + " λ=" + format_double(spec.lambda) : display;
}

// value(item) for each item (one per seed of a group), in order.
template <class Item, class Fn>
std::vector<double> per_item(const std::vector<Item>& items, Fn value) {
  std::vector<double> out;
  out.reserve(items.size());
  for (const auto& item : items) out.push_back(value(item));
  return out;
}

}  // namespace

std::string rewards_header(bool cycle_column) {
  return cycle_column
             ? "method,lambda,seed,cycle,trained_through,task,avg_reward,oracle_reward,random_reward,normalized\n"
             : kRewardsHeader;
}

std::string plant_header(const PlantInfo& plant, bool cycle_column) {
  std::string header =
      cycle_column ? "method,lambda,seed,cycle,trained_through,task," : "method,lambda,seed,trained_through,task,";
  for (const std::string& name : plant.reported_names()) header += name + ",";
  return header + "oracle_net_kw\n";
}

void append_reward_rows(std::string& csv, const RunSpec& spec, const std::string& trained_through,
                        const std::vector<double>& rewards, const ExperimentData& data, std::size_t cycle) {
  for (std::size_t k = 0; k < rewards.size(); ++k) {
    CsvRow row = run_columns(spec);
    if (cycle > 0) row.add(cycle);
    row.add(trained_through)
        .add(data.regimes[k].config.name)
        .add(rewards[k])
        .add(data.oracle_eval[k])
        .add(data.random_eval[k])
        .add(normalized_score(rewards[k], data.oracle_eval[k], data.random_eval[k]));
    csv += row.text();
    csv += '\n';
  }
}

void append_plant_rows(std::string& csv, const RunSpec& spec, const std::string& trained_through,
                       const std::vector<PlantMeans>& plant, const ExperimentData& data, std::size_t cycle) {
  for (std::size_t k = 0; k < plant.size(); ++k) {
    CsvRow row = run_columns(spec);
    if (cycle > 0) row.add(cycle);
    row.add(trained_through).add(data.regimes[k].config.name);
    for (double value : plant[k]) row.add(value);
    row.add(data.oracle_net_kw[k]);
    csv += row.text();
    csv += '\n';
  }
}

std::string plant_csv(const std::vector<RunResult>& runs, const ExperimentData& data) {
  std::string csv = plant_header(*data.protocol.plant, data.protocol.passes > 1);
  for (const auto& run : runs) {
    for (std::size_t j = 0; j < run.plant.size(); ++j) {
      append_plant_rows(csv, run.spec, data.regimes[run.tasks[j]].config.name, run.plant[j], data,
                        data.protocol.passes > 1 ? cycle_of(j, run.tasks.size(), data.protocol.passes) : 0);
    }
  }
  return csv;
}

std::string rewards_csv(const std::vector<RunResult>& runs, const ExperimentData& data) {
  std::string csv = rewards_header(data.protocol.passes > 1);
  for (const auto& run : runs) {
    for (std::size_t j = 0; j < run.rewards.size(); ++j) {
      append_reward_rows(csv, run.spec, data.regimes[run.tasks[j]].config.name, run.rewards[j], data,
                         data.protocol.passes > 1 ? cycle_of(j, run.tasks.size(), data.protocol.passes) : 0);
    }
  }
  return csv;
}

std::string forgetting_csv(const std::vector<RunResult>& runs, const ExperimentData& data, double sp_alpha) {
  CsvTable csv(with_cycle({"method", "lambda", "seed", "task", "forgetting"}, "task", data));
  for (const auto& run : runs) {
    const RunMetrics m = compute_metrics(run.rewards, run.tasks, sp_alpha);
    for (std::size_t j = 0; j < m.forgetting.size(); ++j) {
      CsvRow row = run_columns(run.spec);
      csv.add(add_cycle(row, run, j, data).add(data.regimes[run.tasks[j]].config.name).add(m.forgetting[j]));
    }
  }
  return csv.text();
}

std::string stability_plasticity_csv(const std::vector<RunResult>& runs, double sp_alpha) {
  CsvTable csv({"method", "lambda", "seed", "S", "P", "J_SP", "avg_final"});
  for (const auto& run : runs) {
    const RunMetrics m = compute_metrics(run.rewards, run.tasks, sp_alpha);
    csv.add(run_columns(run.spec).add(m.stability).add(m.plasticity).add(m.j_sp).add(m.avg_final));
  }
  return csv.text();
}

std::string learning_curves_csv(const std::vector<RunResult>& runs, const ExperimentData& data) {
  CsvTable csv(with_cycle({"method", "lambda", "seed", "training_task", "step", "eval_task", "avg_reward"},
                          "training_task", data));
  for (const auto& run : runs) {
    for (const auto& point : run.curve) {
      for (std::size_t k = 0; k < point.rewards.size(); ++k) {
        CsvRow row = run_columns(run.spec);
        csv.add(add_cycle(row, run, point.task, data)
                    .add(data.regimes[run.tasks[point.task]].config.name)
                    .add(static_cast<int>(point.step))
                    .add(data.regimes[k].config.name)
                    .add(point.rewards[k]));
      }
    }
  }
  return csv.text();
}

namespace {

// train_stats.csv's quantities: PPO's when a PPO run (or no run) is there, then SAC's not among
// them when a SAC run is; a run leaves the others' columns blank.
std::vector<std::string> update_columns(const std::vector<RunResult>& runs, std::size_t actions) {
  bool ppo = false, sac = false;
  for (const auto& run : runs) (method_info(run.spec.method).learner == LearnerKind::sac ? sac : ppo) = true;
  std::vector<std::string> names;
  if (ppo || !sac) names = update_quantity_names(LearnerKind::ppo, actions);
  if (sac) {
    for (const std::string& name : update_quantity_names(LearnerKind::sac, actions)) {
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  }
  return names;
}

}  // namespace

std::string train_stats_csv(const std::vector<RunResult>& runs, const ExperimentData& data) {
  std::vector<std::string> columns = with_cycle({"method", "lambda", "seed", "task", "step"}, "task", data);
  const std::size_t actions = data.protocol.plant->action_count();
  const std::vector<std::string> quantities = update_columns(runs, actions);
  columns.insert(columns.end(), quantities.begin(), quantities.end());
  CsvTable csv(columns);
  for (const auto& run : runs) {
    // Where each of the run's quantities goes among the columns.
    const std::vector<std::string> names = update_quantity_names(method_info(run.spec.method).learner, actions);
    std::vector<std::size_t> slot;
    slot.reserve(names.size());
    for (const std::string& name : names)
      slot.push_back(
          static_cast<std::size_t>(std::find(quantities.begin(), quantities.end(), name) - quantities.begin()));
    std::vector<double> values(quantities.size());
    for (const auto& record : run.updates) {
      CsvRow row = run_columns(run.spec);
      add_cycle(row, run, record.task, data)
          .add(data.regimes[run.tasks[record.task]].config.name)
          .add(static_cast<int>(record.step));
      std::fill(values.begin(), values.end(), std::numeric_limits<double>::quiet_NaN());
      for (std::size_t q = 0; q < slot.size(); ++q) values[slot[q]] = record.values[q];
      for (const double v : values) row.add_or_blank(v);
      csv.add(row);
    }
  }
  return csv.text();
}

std::string continual_metrics_csv(const std::vector<RunResult>& runs, const ExperimentData& data) {
  CsvTable csv({"method", "lambda", "seed", "A", "mean_forgetting_normalized", "backward_transfer",
                "mean_forward_transfer", "mean_auc_diff", "reference"});
  for (const auto& run : runs) {
    const ContinualMetrics m = continual_metrics(run, single_task_reference(runs, run.spec.seed), data);
    csv.add(run_columns(run.spec)
                .add(m.average_performance)
                .add_or_blank(m.mean_forgetting_normalized)
                .add_or_blank(m.backward_transfer)
                .add_or_blank(m.mean_forward_transfer)
                .add_or_blank(m.mean_auc_diff)
                .add(m.reference));
  }
  return csv.text();
}

std::string task_metrics_csv(const std::vector<RunResult>& runs, const ExperimentData& data) {
  CsvTable csv(with_cycle({"method", "lambda", "seed", "task", "forgetting_normalized", "auc", "auc_clipped",
                           "auc_single_task", "auc_single_task_clipped", "auc_diff", "forward_transfer"},
                          "task", data));
  for (const auto& run : runs) {
    const ContinualMetrics m = continual_metrics(run, single_task_reference(runs, run.spec.seed), data);
    for (std::size_t j = 0; j < m.tasks.size(); ++j) {
      const TaskTransfer& t = m.tasks[j];
      CsvRow row = run_columns(run.spec);
      csv.add(add_cycle(row, run, j, data)
                  .add(data.regimes[run.tasks[j]].config.name)
                  .add_or_blank(t.forgetting_normalized)
                  .add_or_blank(t.auc)
                  .add_or_blank(t.auc_clipped)
                  .add_or_blank(t.auc_reference)
                  .add_or_blank(t.auc_reference_clipped)
                  .add_or_blank(t.auc_diff)
                  .add_or_blank(t.forward_transfer));
    }
  }
  return csv.text();
}

// Longer than readability-function-size's 80 lines, listed: every metric's rows of summary.csv in one pass over the
// groups. NOLINTNEXTLINE(readability-function-size)
std::string summary_csv(const std::vector<RunResult>& runs, const ExperimentData& data, double sp_alpha) {
  CsvTable csv(
      with_cycle({"method", "lambda", "metric", "trained_through", "task", "mean", "std", "n", "ci_low", "ci_high"},
                 "trained_through", data));
  // `position`: the task position whose cycle the row names (cyclic only); npos: none.
  constexpr std::size_t none = std::string::npos;
  auto add = [&csv, &data](const RunResult& run, const std::string& metric, std::size_t position,
                           const std::string& through, const std::string& task, const std::vector<double>& all) {
    const RunSpec& spec = run.spec;
    std::vector<double> values;
    for (double v : all) {
      if (!std::isnan(v)) values.push_back(v);
    }
    if (values.empty()) return;
    const Summary s = summarize(values);
    const Interval ci = bootstrap_interval(values);
    CsvRow row;
    row.add(spec.method).add(spec.lambda).add(metric);
    if (data.protocol.passes > 1) {
      if (position == none)
        row.add("");
      else
        row.add(cycle_of(position, run.tasks.size(), data.protocol.passes));
    }
    csv.add(row.add(through).add(task).add(s.mean).add(s.std).add(s.n).add(ci.low).add(ci.high));
  };
  for (const auto& group : by_method(runs)) {
    const RunResult& first = *group.front();
    for (std::size_t j = 0; j < first.rewards.size(); ++j) {
      const std::string through = data.regimes[first.tasks[j]].config.name;
      for (std::size_t k = 0; k < first.rewards[j].size(); ++k) {
        const auto reward = per_item(group, [&](const RunResult* run) { return run->rewards[j][k]; });
        const auto normalized =
            per_item(reward, [&](double r) { return normalized_score(r, data.oracle_eval[k], data.random_eval[k]); });
        add(first, "avg_reward", j, through, data.regimes[k].config.name, reward);
        add(first, "normalized", j, through, data.regimes[k].config.name, normalized);
      }
    }
    // Forgetting and S, P, J_SP follow one agent through every task: single_task has none.
    if (method_info(first.spec.method).one_agent) {
      std::vector<RunMetrics> metrics;
      metrics.reserve(group.size());
      for (const RunResult* run : group) metrics.push_back(compute_metrics(run->rewards, run->tasks, sp_alpha));
      for (std::size_t j = 0; j < metrics.front().forgetting.size(); ++j) {
        const auto values = per_item(metrics, [&](const RunMetrics& m) { return m.forgetting[j]; });
        add(first, "forgetting", j, "", data.regimes[first.tasks[j]].config.name, values);
      }
      const std::pair<const char*, double RunMetrics::*> scalars[] = {
          {"S", &RunMetrics::stability},
          {"P", &RunMetrics::plasticity},
          {"J_SP", &RunMetrics::j_sp},
          {"avg_final", &RunMetrics::avg_final},
          {"mean_forgetting", &RunMetrics::mean_forgetting}};
      for (const auto& scalar : scalars) {
        const auto member = scalar.second;  // a named copy: lambdas may not capture structured bindings in clang 14
        add(first, scalar.first, none, "", "", per_item(metrics, [member](const RunMetrics& m) { return m.*member; }));
      }
    }
    std::vector<ContinualMetrics> continual;
    continual.reserve(group.size());
    for (const RunResult* run : group) {
      continual.push_back(continual_metrics(*run, single_task_reference(runs, run->spec.seed), data));
    }
    for (std::size_t j = 0; j < continual.front().tasks.size(); ++j) {
      const std::string task = data.regimes[first.tasks[j]].config.name;
      const std::pair<const char*, double TaskTransfer::*> per_task[] = {
          {"forgetting_normalized", &TaskTransfer::forgetting_normalized},
          {"forward_transfer", &TaskTransfer::forward_transfer},
          {"auc_diff", &TaskTransfer::auc_diff}};
      for (const auto& metric : per_task) {
        const auto member = metric.second;
        add(first, metric.first, j, "", task,
            per_item(continual, [&](const ContinualMetrics& m) { return m.tasks[j].*member; }));
      }
    }
    const std::pair<const char*, double ContinualMetrics::*> continual_scalars[] = {
        {"A", &ContinualMetrics::average_performance},
        {"mean_forgetting_normalized", &ContinualMetrics::mean_forgetting_normalized},
        {"backward_transfer", &ContinualMetrics::backward_transfer},
        {"mean_forward_transfer", &ContinualMetrics::mean_forward_transfer},
        {"mean_auc_diff", &ContinualMetrics::mean_auc_diff}};
    for (const auto& scalar : continual_scalars) {
      const auto member = scalar.second;
      add(first, scalar.first, none, "", "",
          per_item(continual, [member](const ContinualMetrics& m) { return m.*member; }));
    }
    if (data.protocol.nonstationary) {
      add(first, "online_reward", none, "", "",
          per_item(group, [](const RunResult* run) { return run->online.mean_reward(); }));
      add(first, "online_normalized", none, "", "",
          per_item(group, [](const RunResult* run) { return run->online.normalized(); }));
    }
    if (data.protocol.detects && consolidates(first.spec)) {
      std::vector<DetectionStats> detection;
      detection.reserve(group.size());
      for (const RunResult* run : group) detection.push_back(detection_stats(*run, data.protocol));
      add(first, "detection_delay", none, "", "",
          per_item(detection, [](const DetectionStats& d) { return d.mean_delay; }));
      add(first, "false_alarms", none, "", "",
          per_item(detection, [](const DetectionStats& d) { return static_cast<double>(d.false_alarms); }));
      add(first, "missed_boundaries", none, "", "",
          per_item(detection, [](const DetectionStats& d) { return static_cast<double>(d.missed()); }));
    }
    if (data.protocol.passes > 1) {
      std::vector<std::vector<CycleReturn>> returns;
      returns.reserve(group.size());
      for (const RunResult* run : group) returns.push_back(cycle_returns(*run, data));
      for (std::size_t i = 0; i < returns.front().size(); ++i) {
        const CycleReturn& r = returns.front()[i];
        const std::string task = data.regimes[first.tasks[r.position]].config.name;
        add(first, "cycle_forgetting", r.position, "", task,
            per_item(returns, [i](const std::vector<CycleReturn>& v) { return v[i].forgetting; }));
        add(first, "relearn_steps", r.position, "", task,
            per_item(returns, [i](const std::vector<CycleReturn>& v) { return v[i].relearn_steps; }));
      }
    }
  }
  return csv.text();
}

std::string online_metrics_csv(const std::vector<RunResult>& runs) {
  CsvTable csv({"method", "lambda", "seed", "steps", "online_reward", "online_normalized", "reward_sum", "oracle_sum",
                "random_sum"});
  for (const auto& run : runs) {
    const StreamTotals& t = run.online;
    csv.add(run_columns(run.spec)
                .add(static_cast<std::size_t>(t.steps))
                .add(t.mean_reward())
                .add(t.normalized())
                .add(t.reward)
                .add(t.oracle)
                .add(t.random));
  }
  return csv.text();
}

std::string consolidations_csv(const std::vector<RunResult>& runs, const ExperimentData& data) {
  CsvTable csv(
      with_cycle({"method", "lambda", "seed", "step", "task_position", "true_task", "detected", "w1", "strength"},
                 "true_task", data));
  for (const auto& run : runs) {
    for (const ConsolidationEvent& e : run.consolidations) {
      CsvRow row = run_columns(run.spec);
      row.add(static_cast<std::size_t>(e.step)).add(e.task + 1);
      add_cycle(row, run, e.task, data).add(data.regimes[run.tasks[e.task]].config.name);
      if (e.detected >= 0) {
        row.add(static_cast<std::size_t>(e.detected));
      } else {
        row.add("");
      }
      csv.add(row.add_or_blank(e.w1).add(e.strength));
    }
  }
  return csv.text();
}

std::string detection_csv(const std::vector<RunResult>& runs, const ExperimentData& data) {
  CsvTable csv({"method", "lambda", "seed", "detections", "boundaries", "found", "missed", "false_alarms", "mean_delay",
                "max_delay"});
  for (const auto& run : runs) {
    if (!consolidates(run.spec)) continue;
    const DetectionStats d = detection_stats(run, data.protocol);
    csv.add(run_columns(run.spec)
                .add(d.detections)
                .add(d.boundaries)
                .add(d.found)
                .add(d.missed())
                .add(d.false_alarms)
                .add_or_blank(d.mean_delay)
                .add_or_blank(d.max_delay));
  }
  return csv.text();
}

std::string cycle_metrics_csv(const std::vector<RunResult>& runs, const ExperimentData& data) {
  CsvTable csv({"method", "lambda", "seed", "cycle", "task", "forgetting", "relearn_steps"});
  for (const auto& run : runs) {
    for (const CycleReturn& r : cycle_returns(run, data)) {
      csv.add(run_columns(run.spec)
                  .add(r.cycle)
                  .add(data.regimes[run.tasks[r.position]].config.name)
                  .add(r.forgetting)
                  .add_or_blank(r.relearn_steps));
    }
  }
  return csv.text();
}

std::string final_reward_table(const std::vector<RunResult>& runs, const ExperimentData& data) {
  const auto groups = by_method(runs);
  std::vector<std::string> header = {"task", "oracle", "random"};
  for (const auto& group : groups) {
    header.push_back(method_label(group.front()->spec) + " (n=" + std::to_string(group.size()) + ")");
  }
  TextTable table(header);
  for (std::size_t k = 0; k < data.regimes.size(); ++k) {
    std::vector<std::string> row = {data.regimes[k].config.name, format_fixed(data.oracle_eval[k], 4),
                                    format_fixed(data.random_eval[k], 4)};
    for (const auto& group : groups) {
      const Summary s = summarize(per_item(group, [&](const RunResult* run) { return run->rewards.back()[k]; }));
      row.push_back(format_fixed(s.mean, 4) + " ± " + format_fixed(s.std, 4));
    }
    table.add_row(row);
  }
  return table.render();
}

std::string ablation_table(const std::vector<RunResult>& runs, double sp_alpha) {
  TextTable table({"method", "λ", "S (stability)", "P (plasticity)", "J_SP", "n"});
  for (const auto& group : by_method(runs)) {
    std::vector<RunMetrics> metrics;
    metrics.reserve(group.size());
    for (const RunResult* run : group) metrics.push_back(compute_metrics(run->rewards, run->tasks, sp_alpha));
    const auto show = [&](double RunMetrics::*member) {
      const Summary s = summarize(per_item(metrics, [&](const RunMetrics& m) { return m.*member; }));
      return format_fixed(s.mean, 4) + " ± " + format_fixed(s.std, 4);
    };
    const RunSpec& spec = group.front()->spec;
    table.add_row({method_info(spec.method).display, format_double(spec.lambda), show(&RunMetrics::stability),
                   show(&RunMetrics::plasticity), show(&RunMetrics::j_sp), std::to_string(group.size())});
  }
  return table.render();
}

std::string run_list_csv(const std::vector<RunSpec>& specs) {
  CsvTable csv({"method", "lambda", "seed", "run"});
  for (const auto& spec : specs) csv.add(run_columns(spec).add(run_directory_name(spec)));
  return csv.text();
}

std::string runs_csv(const std::vector<RunResult>& runs) {
  CsvTable csv({"method", "lambda", "seed", "status", "tasks_done", "error"});
  for (const auto& run : runs) {
    csv.add(run_columns(run.spec).add(run_status_name(run.status)).add(run.rewards.size()).add(run.error));
  }
  return csv.text();
}

}  // namespace otec
