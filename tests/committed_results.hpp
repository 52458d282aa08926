#pragma once
// Regenerated results against the committed results/: byte for byte where the build is the
// reference build that made them (the portable x86-64-v3 build by GCC 12, on any CPU of that
// level); in any other build — another level, -march=native, another compiler or architecture
// — bytes cannot match, so the check says why once and then compares what the results mean:
// the same files with the same header and rows, and every mean of summary.csv against the
// committed one by Welch's t-test from (mean, std, n), Holm-corrected over the file, none
// significant at 1 %.
#include <filesystem>
#include <string>
#include <vector>

namespace otec::test {

// Whether this build reproduces results/ byte for byte, and if not, why (one line).
bool reference_build();
const char* why_not_reference_build();

// The statistical verdict on two summary.csv texts: the rows compared, the smallest p
// before and after Holm's adjustment, and what failed ("" when nothing did).
struct SummaryComparison {
  std::size_t rows = 0;
  double min_p = 1.0;  // before the correction
  double min_p_holm = 1.0;
  std::string failure;
};
SummaryComparison compare_summaries(const std::string& ours, const std::string& committed);

// `files` of the folder `ours` against those of `committed`, as the build allows (Catch2
// checks: call inside a test case). `hint` says how to regenerate the committed folder.
void check_against_committed(const std::filesystem::path& ours, const std::filesystem::path& committed,
                             const std::vector<std::string>& files, const std::string& hint);

// The header line and the rows of `lines` that belong to `run` ("ppo,0,42,": method, λ, seed).
std::vector<std::string> run_rows(const std::vector<std::string>& lines, const std::string& run);

// Rows (lines) of one run against the committed ones: equal in the reference build; the same
// count and first fields otherwise (one seed has no spread to test against).
void check_rows_against_committed(const std::vector<std::string>& ours, const std::vector<std::string>& committed,
                                  const std::string& what);

}  // namespace otec::test
