// `otec-crl control`: a trained policy as a plant's supervisory controller. Reads a time series
// of measured water temperatures — a file, or a live stream on standard input — and writes the
// setpoints and the plant model's prediction per row (core/experiment/control_session.hpp).
#include <spdlog/spdlog.h>

#include <fstream>
#include <iostream>

#include "app/command.hpp"
#include "core/common/atomic_file.hpp"
#include "core/common/csv.hpp"
#include "core/common/errors.hpp"
#include "core/experiment/control_session.hpp"

namespace otec::app {
namespace {

struct ControlOptions {
  std::string checkpoint;
  std::string input;
  std::string out;
  std::string regime;
  std::string warm_range;  // "LO,HI" °C, or empty: ReadingLimits' default
  std::string cold_range;
};

// "LO,HI" with LO < HI, or an InputError naming the flag.
void parse_range(const std::string& flag, const std::string& text, double& low, double& high) {
  if (text.empty()) return;
  const std::string usage = flag + " " + text + ": expected two numbers LO,HI (°C) with LO < HI, like -2,40";
  const auto comma = text.find(',');
  if (comma == std::string::npos) throw InputError(usage);
  try {
    std::size_t used_low = 0, used_high = 0;
    const double lo = std::stod(text.substr(0, comma), &used_low);
    const double hi = std::stod(text.substr(comma + 1), &used_high);
    if (used_low != comma || used_high != text.size() - comma - 1 || !(lo < hi)) throw InputError(usage);
    low = lo;
    high = hi;
  } catch (const std::logic_error&) {
    throw InputError(usage);
  }
}

// The input's header line, or an InputError when there is none.
std::string header_line(std::istream& in, const std::string& source) {
  std::string line;
  if (!std::getline(in, line)) throw InputError(source + ": empty, expected a CSV header");
  return line;
}

// Measurements on standard input, one setpoint line out per line in, each flushed as it is
// written: a plant's SCADA can pipe its readings through and read the answers live.
void stream_control(ControlSession& session) {
  std::cout << CsvTable(session.output_header()).text() << std::flush;
  std::string line;
  for (std::size_t index = 0; std::getline(std::cin, line); ++index) {
    std::cout << session.step(index, line).text() << '\n' << std::flush;
  }
}

int run_control(const ControlOptions& options) {
  const bool streaming = options.input == "-";
  if (streaming && !options.out.empty()) {
    throw InputError("--out " + options.out + ": with --input - the setpoints stream to standard output");
  }
  ReadingLimits limits;
  parse_range("--warm-range", options.warm_range, limits.warm_min, limits.warm_max);
  parse_range("--cold-range", options.cold_range, limits.cold_min, limits.cold_max);
  const Checkpoint checkpoint = read_checkpoint(options.checkpoint);
  const Config config = load_config_text(checkpoint.config_yaml, options.checkpoint + " (stored config)");
  if (!plant_of(config.env).physical()) {
    throw InputError(options.checkpoint + ": trained on env.plant " + config.env.plant + "; control " +
                     controller_plants_hint());
  }
  const std::string regime = options.regime.empty() ? checkpoint.trained_through : options.regime;
  const PolicySetpoints policy(checkpoint, config, regime);
  const int steps = config.pipeline.features.window.time_steps;
  const std::string source = streaming ? "standard input" : options.input;
  std::ifstream file;
  if (!streaming) {
    file.open(options.input, std::ios::binary);
    if (!file) throw InputError(options.input + ": cannot open (missing or unreadable)");
  }
  std::istream& in = streaming ? std::cin : file;
  ControlSession session(policy, steps, header_line(in, source), source, limits);
  std::string to = "standard output";
  if (streaming) {
    stream_control(session);
  } else {
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    const CsvTable table = session.table(lines);
    if (options.out.empty()) {
      std::cout << table.text();
    } else {
      write_file_atomically(options.out, table.text());
      to = options.out;
    }
  }
  spdlog::info("{} rows from {} (regime {}) to {}: {} ok, {} held, {} without a setpoint", session.rows(),
               options.checkpoint, regime, to, session.count(RowStatus::ok), session.count(RowStatus::held),
               session.count(RowStatus::none));
  return 0;
}

}  // namespace

Command add_control_command(CLI::App& app) {
  auto options = std::make_shared<ControlOptions>();
  CLI::App* sub = app.add_subcommand("control", "Setpoints of a trained policy for measured water temperatures");
  sub->add_option("--checkpoint", options->checkpoint, "a checkpoint of a physical plant (after_<task>.nc)")
      ->required();
  sub->add_option("--input", options->input,
                  "CSV of measurements, one row per time step: cold_c (deep water at the intake, °C) and either "
                  "warm_c (the measured surface water, °C; the window runs over the last features.window.time_steps "
                  "used rows) or the window's SST features sst_mean, sst_std, sst_min, sst_max (°C), with warm_c "
                  "then the water at the plant's warm intake (default sst_mean); an optional time column is copied. "
                  "'-': read the rows from standard input as they come and answer each line at once (streaming)")
      ->required();
  sub->add_option("--out", options->out, "output CSV, written whole at the end (default: standard output)");
  sub->add_option("--regime", options->regime,
                  "the regime whose standardization and penalties apply (default: the task the checkpoint was "
                  "trained through)");
  sub->add_option("--warm-range", options->warm_range,
                  "LO,HI: warm_c and SST readings outside [LO, HI] °C are implausible (default -2,40)");
  sub->add_option("--cold-range", options->cold_range,
                  "LO,HI: cold_c readings outside [LO, HI] °C are implausible (default -2,30)");
  sub->footer(
      "Writes one row per input row: row, time (when given), status, the plant's controls in [0, 1], the plant "
      "model's quantities (for the open cycle warm_flow_m3s, flash_temperature_c, cold_flow_m3s, gross_kw, "
      "vacuum_kw, pumping_kw, net_kw, fresh_water_m3_per_day), the reward as training scored it, and reason.\n"
      "status ok: a fresh setpoint. held: the row's reading was missing, not a number or outside its range, so the "
      "setpoint in force is kept (controls repeated, the model's quantities blank) and reason names the reading. "
      "none: no setpoint yet (no usable reading, or the window not yet full).\n"
      "Streaming: --input - reads a header line, then answers every line with one flushed line.");
  return {sub, [options] { return run_control(*options); }};
}

}  // namespace otec::app
