#include "tests/committed_results.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>
#include <map>
#include <tuple>

#include "core/common/csv_reader.hpp"
#include "core/experiment/metrics.hpp"
#include "tests/cli_runner.hpp"

namespace otec::test {

namespace {

// Says once per process why bytes are not compared.
void explain_once() {
  static bool said = false;
  if (said) return;
  said = true;
  std::cerr << "committed results: compared statistically, not byte for byte: " << why_not_reference_build() << "\n";
}

// The row up to its `fields`-th comma (the whole row if it has fewer).
std::string first_fields(const std::string& row, int fields) {
  std::size_t end = std::string::npos;
  for (int f = 0; f < fields; ++f) {
    end = row.find(',', end == std::string::npos ? 0 : end + 1);
    if (end == std::string::npos) break;
  }
  return row.substr(0, end);
}

}  // namespace

bool reference_build() { return OTEC_REFERENCE_BUILD != 0; }
const char* why_not_reference_build() { return OTEC_NOT_REFERENCE_BECAUSE; }

SummaryComparison compare_summaries(const std::string& ours_text, const std::string& committed_text) {
  const CsvFile ours = CsvFile::parse(ours_text, "summary.csv (regenerated)");
  const CsvFile committed = CsvFile::parse(committed_text, "summary.csv (committed)");
  SummaryComparison verdict;
  if (ours.header() != committed.header()) {
    verdict.failure = "the headers differ";
    return verdict;
  }
  const auto key = [](const CsvFile& f, std::size_t r) {
    std::string k;
    for (const char* column : {"method", "lambda", "metric", "trained_through", "task"}) {
      k += f.text(r, f.column(column)) + ",";
    }
    return k;
  };
  std::map<std::string, std::size_t> committed_rows;
  for (std::size_t r = 0; r < committed.rows(); ++r) committed_rows[key(committed, r)] = r;
  if (ours.rows() != committed.rows()) {
    verdict.failure = "the row counts differ";
    return verdict;
  }
  struct Test {
    std::string row;
    double p;
  };
  std::vector<Test> tests;
  const std::size_t mean = ours.column("mean"), sd = ours.column("std"), n = ours.column("n");
  for (std::size_t r = 0; r < ours.rows(); ++r) {
    const auto found = committed_rows.find(key(ours, r));
    if (found == committed_rows.end()) {
      verdict.failure = "row " + key(ours, r) + " is not in the committed file";
      return verdict;
    }
    const std::size_t c = found->second;
    if (ours.text(r, mean).empty() || committed.text(c, mean).empty()) {
      if (ours.text(r, mean).empty() != committed.text(c, mean).empty())
        verdict.failure = "row " + key(ours, r) + ": a mean is blank in one file only";
      continue;
    }
    const double m1 = ours.number(r, mean), m2 = committed.number(c, mean);
    const double v1 = ours.text(r, sd).empty() ? 0.0 : std::pow(ours.number(r, sd), 2) / ours.number(r, n);
    const double v2 =
        committed.text(c, sd).empty() ? 0.0 : std::pow(committed.number(c, sd), 2) / committed.number(c, n);
    ++verdict.rows;
    if (v1 + v2 == 0.0) {
      // No spread (one seed, or a quantity every seed shares): only rounding may separate them.
      if (std::abs(m1 - m2) > 1e-6 * std::max(1.0, std::abs(m2))) tests.push_back({key(ours, r), 0.0});
      continue;
    }
    const double t = (m1 - m2) / std::sqrt(v1 + v2);
    const double n1 = ours.number(r, n), n2 = committed.number(c, n);
    const double dof = std::pow(v1 + v2, 2) / (v1 * v1 / std::max(1.0, n1 - 1) + v2 * v2 / std::max(1.0, n2 - 1));
    tests.push_back({key(ours, r), student_t_two_sided_p(t, dof)});
  }
  // Holm: the k-th smallest p times (m − k + 1), made monotone.
  std::sort(tests.begin(), tests.end(), [](const Test& a, const Test& b) { return a.p < b.p; });
  double running = 0.0;
  if (!tests.empty()) verdict.min_p = tests.front().p;
  for (std::size_t k = 0; k < tests.size(); ++k) {
    running = std::max(running, std::min(1.0, static_cast<double>(tests.size() - k) * tests[k].p));
    verdict.min_p_holm = std::min(verdict.min_p_holm, running);
    if (running < 0.01 && verdict.failure.empty()) {
      verdict.failure =
          "row " + tests[k].row + " differs significantly (Holm-adjusted p " + std::to_string(running) + ")";
    }
  }
  return verdict;
}

void check_against_committed(const std::filesystem::path& ours, const std::filesystem::path& committed,
                             const std::vector<std::string>& files, const std::string& hint) {
  if (reference_build()) {
    for (const auto& file : files) {
      INFO((committed / file).string() << " (" << hint << " if a change is intended)");
      CHECK(slurp(ours / file) == slurp(committed / file));
    }
    return;
  }
  explain_once();
  for (const auto& file : files) {
    INFO((committed / file).string());
    const auto mine = lines(slurp(ours / file)), theirs = lines(slurp(committed / file));
    REQUIRE(!mine.empty());
    CHECK(mine.front() == theirs.front());  // the header
    CHECK(mine.size() == theirs.size());
    if (file == "summary.csv") {
      const SummaryComparison verdict = compare_summaries(slurp(ours / file), slurp(committed / file));
      std::cerr << "committed results: " << (committed / file).string() << ": " << verdict.rows
                << " means compared, smallest p " << verdict.min_p << " (Holm-adjusted " << verdict.min_p_holm << ")\n";
      INFO(verdict.failure);
      CHECK(verdict.failure.empty());
    }
  }
}

void check_rows_against_committed(const std::vector<std::string>& ours, const std::vector<std::string>& committed,
                                  const std::string& what) {
  INFO(what);
  if (reference_build()) {
    CHECK(ours == committed);
    return;
  }
  explain_once();
  REQUIRE(ours.size() == committed.size());
  for (std::size_t r = 0; r < ours.size(); ++r) CHECK(first_fields(ours[r], 3) == first_fields(committed[r], 3));
}

std::vector<std::string> run_rows(const std::vector<std::string>& lines, const std::string& run) {
  std::vector<std::string> rows;
  for (const auto& row : lines) {
    if (row.rfind(run, 0) == 0 || row.rfind("method,", 0) == 0) rows.push_back(row);
  }
  return rows;
}

}  // namespace otec::test
