#include "core/common/csv.hpp"

#include <cmath>

#include "core/common/format.hpp"

namespace otec {

void CsvRow::separate() {
  if (!empty_) text_.push_back(',');
  empty_ = false;
}

CsvRow& CsvRow::add(const std::string& text) {
  separate();
  text_.append(csv_field(text));
  return *this;
}

CsvRow& CsvRow::add(double value) {
  separate();
  text_.append(format_double(value));
  return *this;
}

CsvRow& CsvRow::add_or_blank(double value) {
  if (std::isnan(value)) {
    separate();
    return *this;
  }
  return add(value);
}

CsvRow& CsvRow::add(int value) {
  separate();
  text_.append(std::to_string(value));
  return *this;
}

CsvRow& CsvRow::add(std::size_t value) {
  separate();
  text_.append(std::to_string(value));
  return *this;
}

CsvTable::CsvTable(const std::vector<std::string>& columns) {
  CsvRow header;
  for (const auto& c : columns) header.add(c);
  add(header);
}

void CsvTable::add(const CsvRow& row) {
  text_.append(row.text());
  text_.push_back('\n');
}

}  // namespace otec
