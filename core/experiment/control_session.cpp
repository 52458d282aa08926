#include "core/experiment/control_session.hpp"

#include <charconv>
#include <cmath>

#include "core/common/csv_reader.hpp"
#include "core/common/errors.hpp"
#include "core/common/format.hpp"

namespace otec {
namespace {

const char* const kFeatureColumns[kFeatureCount] = {"sst_mean", "sst_std", "sst_min", "sst_max"};

std::optional<std::size_t> optional_column(const CsvFile& header, const std::string& name) {
  if (!header.has_column(name)) return std::nullopt;
  return header.column(name);
}

}  // namespace

const char* row_status_name(RowStatus status) {
  switch (status) {
    case RowStatus::ok:
      return "ok";
    case RowStatus::held:
      return "held";
    case RowStatus::none:
      return "none";
  }
  return "?";
}

ControlSession::ControlSession(const PolicySetpoints& policy, int window_steps, const std::string& header_line,
                               const std::string& source, const ReadingLimits& limits)
    : policy_(policy), window_steps_(static_cast<std::size_t>(std::max(window_steps, 1))), limits_(limits) {
  // The header alone, as a CSV file without rows: its column lookup names the source in errors.
  const CsvFile header = CsvFile::parse(header_line, source);
  input_header_ = header.header();
  cold_column_ = header.column("cold_c");
  time_column_ = optional_column(header, "time");
  warm_column_ = optional_column(header, "warm_c");
  if (header.has_column("sst_mean")) {
    // The window's features as given (e.g. from a gridded SST product around the site);
    // warm_c, when present, is the water at the plant's warm intake.
    for (const char* name : kFeatureColumns) feature_columns_.push_back(header.column(name));
  } else {
    warm_column_ = header.column("warm_c");
  }
  header_ = {"row"};
  if (time_column_) header_.emplace_back("time");
  header_.emplace_back("status");
  // The setpoints (the plant's controls), the plant model's quantities, the reward.
  for (const std::string& c : policy_.plant().actions) header_.push_back(c);
  for (const PlantQuantity& q : policy_.plant().quantities) header_.push_back(q.name);
  header_.emplace_back("reward");
  header_.emplace_back("reason");
}

std::optional<double> ControlSession::reading(const std::vector<std::string>& fields, std::size_t column, double low,
                                              double high, std::string& reason) const {
  const std::string& s = fields[column];
  const std::string& name = input_header_[column];
  if (!reason.empty()) return std::nullopt;  // the row's first problem is the one reported
  if (s.empty()) {
    reason = name + " missing";
    return std::nullopt;
  }
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) {
    reason = name + " '" + s + "' is not a number";
    return std::nullopt;
  }
  if (v < low || v > high) {
    reason = name + " " + s + " outside [" + format_double(low) + ", " + format_double(high) + "]";
    return std::nullopt;
  }
  return v;
}

ScreenedRow ControlSession::screen(const std::string& line) {
  ScreenedRow out;
  try {
    out.fields = csv_fields(line, "input");
  } catch (const InputError&) {
    out.reason = "not a CSV line";
    return out;
  }
  const std::vector<std::string>& fields = out.fields;
  if (fields.size() != input_header_.size()) {
    out.reason = std::to_string(fields.size()) + " fields, the header has " + std::to_string(input_header_.size());
    return out;
  }
  std::string& why = out.reason;
  Measurement m;
  const auto cold = reading(fields, cold_column_, limits_.cold_min, limits_.cold_max, why);
  if (feature_columns_.empty()) {
    const auto warm = reading(fields, *warm_column_, limits_.warm_min, limits_.warm_max, why);
    if (!warm || !cold) return out;
    // Only used readings enter the window, so a gap shifts it instead of poisoning it.
    window_.push_back(*warm);
    if (window_.size() > window_steps_) window_.pop_front();
    if (window_.size() < window_steps_) {
      why = "window: " + std::to_string(window_.size()) + " of " + std::to_string(window_steps_) + " readings";
      return out;
    }
    const std::vector<double> series(window_.begin(), window_.end());
    out.measurement =
        point_windows(series, std::vector<double>(window_steps_, *cold), static_cast<int>(window_steps_)).back();
    return out;
  }
  const double span = limits_.warm_max - limits_.warm_min;
  const double lows[kFeatureCount] = {limits_.warm_min, 0.0, limits_.warm_min, limits_.warm_min};
  const double highs[kFeatureCount] = {limits_.warm_max, span, limits_.warm_max, limits_.warm_max};
  for (std::size_t k = 0; k < kFeatureCount; ++k) {
    const auto v = reading(fields, feature_columns_[k], lows[k], highs[k], why);
    if (v) m.sst[k] = *v;
  }
  if (warm_column_) {
    const auto warm = reading(fields, *warm_column_, limits_.warm_min, limits_.warm_max, why);
    if (warm) m.warm = *warm;
  }
  if (!why.empty() || !cold) return out;
  if (m.sst[2] > m.sst[0] || m.sst[0] > m.sst[3]) {
    why = "sst_mean outside [sst_min, sst_max]";
    return out;
  }
  m.cold = *cold;
  out.measurement = m;
  return out;
}

CsvRow ControlSession::row(std::size_t index, const ScreenedRow& screened, const Setpoint* fresh) {
  const std::vector<std::string>& fields = screened.fields;
  if (fresh != nullptr) in_force_ = fresh->controls;
  const RowStatus status = fresh != nullptr ? RowStatus::ok : in_force_ ? RowStatus::held : RowStatus::none;
  ++counts_[static_cast<std::size_t>(status)];
  const PlantInfo& plant = policy_.plant();
  CsvRow row;
  row.add(index + 1);
  if (time_column_) row.add(*time_column_ < fields.size() ? fields[*time_column_] : std::string());
  row.add(row_status_name(status));
  for (std::size_t a = 0; a < plant.action_count(); ++a) {
    row.add_or_blank(in_force_ ? (*in_force_)[a] : std::nan(""));
  }
  // The model's prediction needs this row's water: only a fresh setpoint has one.
  for (std::size_t q = 0; q < plant.quantities.size(); ++q) row.add_or_blank(fresh ? fresh->plant[q] : std::nan(""));
  row.add_or_blank(fresh ? fresh->reward : std::nan(""));
  row.add(screened.reason);
  return row;
}

CsvRow ControlSession::step(std::size_t index, const std::string& line) {
  const ScreenedRow screened = screen(line);
  if (!screened.measurement) return row(index, screened, nullptr);
  const std::vector<Setpoint> fresh = policy_({*screened.measurement});
  return row(index, screened, &fresh.front());
}

CsvTable ControlSession::table(const std::vector<std::string>& lines) {
  std::vector<ScreenedRow> screened;
  std::vector<Measurement> used;
  for (const std::string& line : lines) {
    screened.push_back(screen(line));
    if (screened.back().measurement) used.push_back(*screened.back().measurement);
  }
  const std::vector<Setpoint> fresh = policy_(used);
  CsvTable table(header_);
  std::size_t next = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    table.add(row(i, screened[i], screened[i].measurement ? &fresh[next++] : nullptr));
  }
  return table;
}

}  // namespace otec
