#pragma once
// Tidy CSV text: one header, one row per observation, numbers that round-trip.
#include <string>
#include <vector>

namespace otec {

class CsvRow {
 public:
  CsvRow& add(const std::string& text);  // quoted when needed
  CsvRow& add(const char* text) { return add(std::string(text)); }
  CsvRow& add(double value);  // shortest round-trip form
  // The number, or an empty field (NaN to pandas) when it is NaN: a figure not defined.
  CsvRow& add_or_blank(double value);
  CsvRow& add(int value);
  CsvRow& add(std::size_t value);
  const std::string& text() const { return text_; }

 private:
  void separate();
  std::string text_;
  bool empty_ = true;
};

class CsvTable {
 public:
  explicit CsvTable(const std::vector<std::string>& columns);
  void add(const CsvRow& row);
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

}  // namespace otec
