#pragma once
// A table for the terminal (columns padded to their widest cell) or as GitHub Markdown.
#include <string>
#include <vector>

namespace otec {

class TextTable {
 public:
  explicit TextTable(std::vector<std::string> header) : header_(std::move(header)) {}
  void add_row(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  std::string render() const;
  std::string markdown() const;  // `|` in cells is escaped

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace otec
