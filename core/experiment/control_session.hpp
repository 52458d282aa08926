#pragma once
// `otec-crl control` row by row: one input row of measurements in, one output row out, the
// same whether the rows come from a file or, one line at a time, from a live stream. A plant's
// record has gaps and bad readings, so a row that cannot be read or lies outside the plausible
// range does not stop the run: the setpoint in force is held and the row says why
// (docs/commands.md, "Missing and implausible readings").
#include <array>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "core/common/csv.hpp"
#include "core/experiment/setpoints.hpp"

namespace otec {

// The range a reading must lie in to be used, °C. Sea water freezes near −2 °C; no ocean's
// surface exceeds about 35 °C, and an intake at depth is colder than any surface.
struct ReadingLimits {
  double warm_min = -2.0;  // warm_c and the SST features (lower bound)
  double warm_max = 40.0;  // warm_c and the SST features (upper bound)
  double cold_min = -2.0;  // cold_c (lower bound)
  double cold_max = 30.0;  // cold_c (upper bound)
};

// What the session did with a row.
enum class RowStatus {
  ok,    // a fresh setpoint from this row's measurements
  held,  // the reading was missing or implausible: the last setpoint stays in force
  none,  // no setpoint yet (no usable reading so far, or the window not yet full)
};
const char* row_status_name(RowStatus status);

// A row's fields and its measurement when it can be used, else why not.
struct ScreenedRow {
  std::vector<std::string> fields;
  std::optional<Measurement> measurement;
  std::string reason;  // empty when the row was used
};

// One line is one row (a stream's line is a record: no line break inside a quoted field), so a
// file and a stream are read alike, and a line the CSV grammar cannot split or of the wrong
// width is one more bad reading.
class ControlSession {
 public:
  // `header_line`: the input's columns (cold_c, and warm_c or the SST features; time optional).
  // `source` names the input in errors. Throws InputError when a needed column is missing.
  ControlSession(const PolicySetpoints& policy, int window_steps, const std::string& header_line,
                 const std::string& source, const ReadingLimits& limits);

  const std::vector<std::string>& output_header() const { return header_; }
  // One input line: checks its readings and, in single-series mode, adds a used warm reading
  // to the window. Call once per line, in order.
  ScreenedRow screen(const std::string& line);
  // The output row of input row `index` (0-based) from its screening and, when it was used,
  // its fresh setpoint; remembers the setpoint in force.
  CsvRow row(std::size_t index, const ScreenedRow& screened, const Setpoint* fresh);
  // screen → policy → row for one line (the streaming path).
  CsvRow step(std::size_t index, const std::string& line);
  // All lines at once, the policy evaluated in one batch (the file path): the same rows as
  // step() on each line in turn.
  CsvTable table(const std::vector<std::string>& lines);
  // Rows written so far, and how many had each status.
  std::size_t rows() const { return counts_[0] + counts_[1] + counts_[2]; }
  std::size_t count(RowStatus status) const { return counts_[static_cast<std::size_t>(status)]; }

 private:
  std::optional<double> reading(const std::vector<std::string>& fields, std::size_t column, double low, double high,
                                std::string& reason) const;

  const PolicySetpoints& policy_;
  std::size_t window_steps_;
  ReadingLimits limits_;
  std::vector<std::string> input_header_;
  std::size_t cold_column_ = 0;
  std::optional<std::size_t> time_column_, warm_column_;
  std::vector<std::size_t> feature_columns_;  // empty: single-series mode (warm_c windows)
  std::vector<std::string> header_;
  std::deque<double> window_;              // the last used warm readings (single-series mode)
  std::optional<ControlVector> in_force_;  // the setpoint a held row keeps
  std::array<std::size_t, 3> counts_{};    // rows by RowStatus
};

}  // namespace otec
