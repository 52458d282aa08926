#include "core/experiment/results_io.hpp"

#include <array>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

#include "core/common/atomic_file.hpp"
#include "core/common/csv_reader.hpp"
#include "core/common/errors.hpp"
#include "core/experiment/machine_record.hpp"
#include "core/experiment/method_table.hpp"
#include "core/experiment/results_csv.hpp"

namespace otec {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open (is this a results directory of train or ablate?)");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

using RunKey = std::tuple<std::string, double, int>;

RunKey run_key(const CsvFile& csv, std::size_t row) {
  return {csv.text(row, csv.column("method")), csv.number(row, csv.column("lambda")),
          csv.integer(row, csv.column("seed"))};
}

// The regime named in a field, by its index in regimes.csv.
std::size_t regime_at(const CsvFile& csv, std::size_t row, std::size_t column, const ExperimentData& data) {
  try {
    return data.index_of(csv.text(row, column));
  } catch (const InputError& e) {
    throw InputError(csv.source() + ":" + std::to_string(row + 2) + ": " + e.what());
  }
}

std::vector<RegimeRow> read_regimes(const CsvFile& csv) {
  std::vector<RegimeRow> rows;
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    RegimeRow row;
    row.name = csv.text(r, csv.column("regime"));
    row.description = csv.text(r, csv.column("description"));
    row.n_train = csv.integer(r, csv.column("n_train"));
    row.n_eval = csv.integer(r, csv.column("n_eval"));
    row.mu_sst = csv.number(r, csv.column("mu_sst"));
    row.sigma_sst = csv.number(r, csv.column("sigma_sst"));
    row.min_sst = csv.number(r, csv.column("min_sst"));
    row.max_sst = csv.number(r, csv.column("max_sst"));
    row.dt_hat_mean = csv.number(r, csv.column("dt_hat_mean"));
    row.oracle_train = csv.number(r, csv.column("oracle_train"));
    row.oracle_eval = csv.number(r, csv.column("oracle_eval"));
    row.random_eval = csv.number(r, csv.column("random_eval"));
    if (csv.has_column("oracle_net_kw")) row.oracle_net_kw = csv.number(r, csv.column("oracle_net_kw"));
    rows.push_back(row);
  }
  if (rows.empty()) throw InputError(csv.source() + ": no regimes");
  return rows;
}

ExperimentData reference_of(const std::vector<RegimeRow>& rows) {
  ExperimentData data;
  for (const auto& row : rows) {
    Regime regime;
    regime.config.name = row.name;
    regime.config.description = row.description;
    data.regimes.push_back(regime);
    data.oracle_train.push_back(row.oracle_train);
    data.oracle_eval.push_back(row.oracle_eval);
    data.random_eval.push_back(row.random_eval);
    if (row.oracle_net_kw) data.oracle_net_kw.push_back(*row.oracle_net_kw);
  }
  return data;
}

// The run a row of a per-run file belongs to; one that rewards.csv lacks is an error naming the line.
RunResult& run_of_row(const CsvFile& csv, std::size_t r, const std::map<RunKey, std::size_t>& index,
                      std::vector<RunResult>& runs) {
  const auto it = index.find(run_key(csv, r));
  if (it == index.end()) {
    throw InputError(csv.source() + ":" + std::to_string(r + 2) + ": a run that rewards.csv does not have");
  }
  return runs[it->second];
}

// The position, from `start` on, of the run's task on `regime` (in the row's cycle under
// `cyclic`); a task the run did not train there is an error naming the line.
std::size_t task_position(const CsvFile& csv, std::size_t r, const RunResult& run, std::size_t regime,
                          std::size_t start, const ExperimentData& data, const char* what) {
  const bool cycles = data.protocol.passes > 1;
  const auto cycle = cycles ? static_cast<std::size_t>(csv.integer(r, csv.column("cycle"))) : 1;
  std::size_t task = start;
  while (task < run.tasks.size() &&
         (run.tasks[task] != regime || (cycles && cycle_of(task, run.tasks.size(), data.protocol.passes) != cycle))) {
    ++task;
  }
  if (task == run.tasks.size()) throw InputError(csv.source() + ":" + std::to_string(r + 2) + ": " + what);
  return task;
}

// plant.csv: per run, R's evaluations in order, the plant's output on every regime.
void read_plant(const CsvFile& csv, const ExperimentData& data, const std::map<RunKey, std::size_t>& index,
                std::vector<RunResult>& runs) {
  const std::size_t task_col = csv.column("task");
  const std::vector<std::string> names = data.protocol.plant->reported_names();
  std::vector<std::size_t> columns;
  columns.reserve(names.size());
  for (const std::string& name : names) columns.push_back(csv.column(name));
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    RunResult& run = run_of_row(csv, r, index, runs);
    const std::size_t task = regime_at(csv, r, task_col, data);
    if (run.plant.empty() || run.plant.back().size() == data.regimes.size()) run.plant.emplace_back();
    if (task != run.plant.back().size() || run.plant.size() > run.rewards.size()) {
      throw InputError(csv.source() + ":" + std::to_string(r + 2) +
                       ": expected every regime in regimes.csv order after each trained task, as in rewards.csv");
    }
    PlantMeans values;
    values.reserve(columns.size());
    for (std::size_t column : columns) values.push_back(csv.number(r, column));
    run.plant.back().push_back(values);
  }
}

// rewards.csv holds, per run in order, R[j][k] for each trained task j and every regime k.
std::vector<RunResult> read_rewards(const CsvFile& csv, const ExperimentData& data,
                                    std::map<RunKey, std::size_t>& index) {
  std::vector<RunResult> runs;
  const std::size_t through_col = csv.column("trained_through"), task_col = csv.column("task");
  const std::size_t reward_col = csv.column("avg_reward");
  const std::size_t regimes = data.regimes.size();
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    const RunKey key = run_key(csv, r);
    auto it = index.find(key);
    if (it == index.end()) {
      it = index.emplace(key, runs.size()).first;
      RunResult run;
      run.spec = {std::get<0>(key), std::get<1>(key), std::get<2>(key)};
      runs.push_back(run);
    } else if (it->second + 1 != runs.size()) {
      throw InputError(csv.source() + ":" + std::to_string(r + 2) + ": rows of run " + runs[it->second].spec.label() +
                       " are not contiguous");
    }
    RunResult& run = runs[it->second];
    const std::size_t through = regime_at(csv, r, through_col, data);
    const std::size_t task = regime_at(csv, r, task_col, data);
    if (run.rewards.empty() || run.rewards.back().size() == regimes) {
      run.tasks.push_back(through);
      run.rewards.emplace_back();
    }
    if (through != run.tasks.back() || task != run.rewards.back().size()) {
      throw InputError(csv.source() + ":" + std::to_string(r + 2) +
                       ": expected every regime in regimes.csv order after each trained task");
    }
    run.rewards.back().push_back(csv.number(r, reward_col));
  }
  for (const auto& run : runs) {
    if (run.rewards.back().size() != regimes) {
      throw InputError(csv.source() + ": run " + run.spec.label() + " ends with an incomplete row of R");
    }
  }
  return runs;
}

// learning_curves.csv: per run, per evaluation point, one row for every regime in order.
void read_curves(const CsvFile& csv, const ExperimentData& data, const std::map<RunKey, std::size_t>& index,
                 std::vector<RunResult>& runs) {
  const std::size_t training_col = csv.column("training_task"), step_col = csv.column("step");
  const std::size_t eval_col = csv.column("eval_task"), reward_col = csv.column("avg_reward");
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    RunResult& run = run_of_row(csv, r, index, runs);
    const std::size_t training = regime_at(csv, r, training_col, data);
    const long step = csv.integer(r, step_col);
    const std::size_t eval = regime_at(csv, r, eval_col, data);
    if (run.curve.empty() || run.curve.back().rewards.size() == data.regimes.size()) {
      const std::size_t task = task_position(csv, r, run, training, 0, data, "training task not trained by this run");
      run.curve.push_back({task, step, {}});
    }
    if (eval != run.curve.back().rewards.size() || step != run.curve.back().step) {
      throw InputError(csv.source() + ":" + std::to_string(r + 2) +
                       ": expected every regime in regimes.csv order at each step");
    }
    run.curve.back().rewards.push_back(csv.number(r, reward_col));
  }
}

// train_stats.csv: per run, its updates in order; a run's task positions never go back.
void read_updates(const CsvFile& csv, const ExperimentData& data, const std::map<RunKey, std::size_t>& index,
                  std::vector<RunResult>& runs) {
  const std::size_t task_col = csv.column("task"), step_col = csv.column("step");
  const std::size_t actions = data.protocol.plant->action_count();
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    RunResult& run = run_of_row(csv, r, index, runs);
    std::vector<std::size_t> columns;
    for (const std::string& name : update_quantity_names(method_info(run.spec.method).learner, actions))
      columns.push_back(csv.column(name));
    const std::size_t regime = regime_at(csv, r, task_col, data);
    const std::size_t task = task_position(csv, r, run, regime, run.updates.empty() ? 0 : run.updates.back().task, data,
                                           "task not trained by this run, or out of order");
    std::vector<double> values(columns.size());
    for (std::size_t q = 0; q < values.size(); ++q) {
      values[q] =
          csv.text(r, columns[q]).empty() ? std::numeric_limits<double>::quiet_NaN() : csv.number(r, columns[q]);
    }
    run.updates.push_back({task, csv.integer(r, step_col), std::move(values)});
  }
}

// online_metrics.csv: one row per run, the sums behind the online reward.
void read_online(const CsvFile& csv, const std::map<RunKey, std::size_t>& index, std::vector<RunResult>& runs) {
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    const auto it = index.find(run_key(csv, r));
    if (it == index.end()) continue;  // a run that did not complete
    StreamTotals& t = runs[it->second].online;
    t.steps = csv.integer(r, csv.column("steps"));
    t.reward = csv.number(r, csv.column("reward_sum"));
    t.oracle = csv.number(r, csv.column("oracle_sum"));
    t.random = csv.number(r, csv.column("random_sum"));
  }
}

// consolidations.csv: per run, every consolidation in order.
void read_consolidations(const CsvFile& csv, const std::map<RunKey, std::size_t>& index, std::vector<RunResult>& runs) {
  const std::size_t detected_col = csv.column("detected"), w1_col = csv.column("w1");
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    const auto it = index.find(run_key(csv, r));
    if (it == index.end()) continue;
    ConsolidationEvent e;
    e.step = csv.integer(r, csv.column("step"));
    e.task = static_cast<std::size_t>(csv.integer(r, csv.column("task_position")) - 1);
    e.detected = csv.text(r, detected_col).empty() ? -1 : csv.integer(r, detected_col);
    e.w1 = csv.text(r, w1_col).empty() ? std::numeric_limits<double>::quiet_NaN() : csv.number(r, w1_col);
    e.strength = csv.number(r, csv.column("strength"));
    runs[it->second].consolidations.push_back(e);
  }
}

}  // namespace

ResultSet load_results(const std::filesystem::path& dir) {
  ResultSet set;
  set.directory = dir;
  set.config_yaml = read_text(dir / "config.resolved.yaml");
  set.config = load_config_text(set.config_yaml, (dir / "config.resolved.yaml").string());
  set.regimes_text = read_text(dir / "regimes.csv");
  set.regimes = read_regimes(CsvFile::parse(set.regimes_text, (dir / "regimes.csv").string()));
  set.reference = reference_of(set.regimes);
  set.reference.protocol = protocol_of(set.config);
  std::map<RunKey, std::size_t> index;
  set.runs = read_rewards(CsvFile::read(dir / "rewards.csv"), set.reference, index);
  read_curves(CsvFile::read(dir / "learning_curves.csv"), set.reference, index, set.runs);
  // Diagnostics are optional: results written before them, or by a shard without them.
  if (set.reference.protocol.train_stats && std::filesystem::exists(dir / "train_stats.csv"))
    read_updates(CsvFile::read(dir / "train_stats.csv"), set.reference, index, set.runs);
  if (!set.reference.oracle_net_kw.empty())
    read_plant(CsvFile::read(dir / "plant.csv"), set.reference, index, set.runs);
  if (set.reference.protocol.nonstationary) {
    read_online(CsvFile::read(dir / "online_metrics.csv"), index, set.runs);
    read_consolidations(CsvFile::read(dir / "consolidations.csv"), index, set.runs);
  }
  return set;
}

std::vector<RunResult> complete_runs(const std::vector<RunResult>& runs) {
  std::vector<RunResult> complete;
  for (const auto& run : runs) {
    if (run.complete()) complete.push_back(run);
  }
  return complete;
}

void write_result_files(const std::filesystem::path& out, const std::string& config_yaml,
                        const std::string& regimes_text, const std::vector<RunResult>& runs, const ExperimentData& data,
                        double sp_alpha) {
  const std::vector<RunResult> complete = complete_runs(runs);
  write_file_atomically(out / "config.resolved.yaml", config_yaml);
  write_file_atomically(out / "regimes.csv", regimes_text);
  write_file_atomically(out / "rewards.csv", rewards_csv(complete, data));
  write_file_atomically(out / "forgetting.csv", forgetting_csv(complete, data, sp_alpha));
  write_file_atomically(out / "stability_plasticity.csv", stability_plasticity_csv(complete, sp_alpha));
  write_file_atomically(out / "learning_curves.csv", learning_curves_csv(complete, data));
  if (data.protocol.train_stats) write_file_atomically(out / "train_stats.csv", train_stats_csv(complete, data));
  write_file_atomically(out / "continual_metrics.csv", continual_metrics_csv(complete, data));
  write_file_atomically(out / "task_metrics.csv", task_metrics_csv(complete, data));
  write_file_atomically(out / "summary.csv", summary_csv(complete, data, sp_alpha));
  if (!data.oracle_net_kw.empty()) write_file_atomically(out / "plant.csv", plant_csv(complete, data));
  if (data.protocol.nonstationary) {
    write_file_atomically(out / "online_metrics.csv", online_metrics_csv(complete));
    write_file_atomically(out / "consolidations.csv", consolidations_csv(complete, data));
    if (data.protocol.detects) write_file_atomically(out / "detection.csv", detection_csv(complete, data));
    if (data.protocol.passes > 1) write_file_atomically(out / "cycle_metrics.csv", cycle_metrics_csv(complete, data));
  }
  write_file_atomically(out / "runs.csv", runs_csv(runs));
  write_file_atomically(out / "machine.yaml", machine_yaml());
}

}  // namespace otec
