#pragma once
// Reads the tidy CSVs this project writes (RFC 4180 quoting), for commands that work on
// results rather than runs (merge, report). Errors name the file, line and column.
#include <filesystem>
#include <string>
#include <vector>

namespace otec {

// The fields of one CSV record given as one line (no line break inside a quoted field: a
// stream's line is a record). Throws InputError, naming `source`, on an unterminated quote.
std::vector<std::string> csv_fields(const std::string& line, const std::string& source);

class CsvFile {
 public:
  // Throws InputError if the file is missing, has no header or a row of the wrong width.
  static CsvFile read(const std::filesystem::path& path);
  static CsvFile parse(const std::string& text, const std::string& source);

  const std::string& source() const { return source_; }
  const std::vector<std::string>& header() const { return header_; }
  std::size_t rows() const { return rows_.size(); }
  // Column index by name; throws InputError naming the file and the column.
  std::size_t column(const std::string& name) const;
  bool has_column(const std::string& name) const;
  const std::string& text(std::size_t row, std::size_t column) const { return rows_[row][column]; }
  // The field as a number (exact inverse of format_double); throws InputError naming file:line.
  double number(std::size_t row, std::size_t column) const;
  int integer(std::size_t row, std::size_t column) const;

 private:
  std::string source_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
  [[noreturn]] void fail(std::size_t row, std::size_t column, const std::string& what) const;
};

}  // namespace otec
