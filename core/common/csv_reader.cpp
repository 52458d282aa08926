#include "core/common/csv_reader.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>

#include "core/common/errors.hpp"

namespace otec {
namespace {

// Splits CSV text into records of fields; quoted fields may hold commas, quotes ("") and newlines.
std::vector<std::vector<std::string>> split_records(const std::string& text, const std::string& source) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false, field_started = false;
  std::size_t line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field.push_back('"');
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line;
        field.push_back(c);
      }
    } else if (c == '"' && !field_started) {
      quoted = field_started = true;
    } else if (c == ',') {
      record.push_back(std::move(field));
      field.clear();
      field_started = false;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      record.push_back(std::move(field));
      field.clear();
      field_started = false;
      records.push_back(std::move(record));
      record.clear();
      ++line;
    } else {
      field.push_back(c);
      field_started = true;
    }
  }
  if (quoted) throw InputError(source + ":" + std::to_string(line) + ": unterminated quoted field");
  if (field_started || !record.empty()) {
    record.push_back(std::move(field));
    records.push_back(std::move(record));
  }
  return records;
}

}  // namespace

std::vector<std::string> csv_fields(const std::string& line, const std::string& source) {
  auto records = split_records(line, source);
  if (records.size() > 1) throw InputError(source + ": a line break inside a quoted field");
  return records.empty() ? std::vector<std::string>{std::string()} : std::move(records.front());
}

CsvFile CsvFile::read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open (missing or unreadable)");
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path.string());
}

CsvFile CsvFile::parse(const std::string& text, const std::string& source) {
  CsvFile file;
  file.source_ = source;
  auto records = split_records(text, source);
  if (records.empty()) throw InputError(source + ": empty file, expected a CSV header");
  file.header_ = std::move(records.front());
  for (std::size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != file.header_.size()) {
      throw InputError(source + ":" + std::to_string(r + 1) + ": " + std::to_string(records[r].size()) +
                       " fields, the header has " + std::to_string(file.header_.size()));
    }
    file.rows_.push_back(std::move(records[r]));
  }
  return file;
}

std::size_t CsvFile::column(const std::string& name) const {
  for (std::size_t c = 0; c < header_.size(); ++c) {
    if (header_[c] == name) return c;
  }
  throw InputError(source_ + ": no column '" + name + "'");
}

bool CsvFile::has_column(const std::string& name) const {
  return std::find(header_.begin(), header_.end(), name) != header_.end();
}

void CsvFile::fail(std::size_t row, std::size_t column, const std::string& what) const {
  throw InputError(source_ + ":" + std::to_string(row + 2) + ": column " + header_[column] + ": " + what);
}

double CsvFile::number(std::size_t row, std::size_t column) const {
  const std::string& s = rows_[row][column];
  double value = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size()) fail(row, column, "'" + s + "' is not a number");
  return value;
}

int CsvFile::integer(std::size_t row, std::size_t column) const {
  const std::string& s = rows_[row][column];
  int value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size()) fail(row, column, "'" + s + "' is not an integer");
  return value;
}

}  // namespace otec
