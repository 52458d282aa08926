#pragma once
// Number and string formatting shared by CSV writers, tables and config output.
#include <string>
#include <vector>

namespace otec {

// Shortest text that reads back to the same double (std::to_chars), so CSVs round-trip.
std::string format_double(double value);
// Fixed number of decimals, for tables meant for people.
std::string format_fixed(double value, int decimals);
std::string join(const std::vector<std::string>& parts, const std::string& separator);
// Quotes a CSV field when it holds a comma, quote or newline (RFC 4180).
std::string csv_field(const std::string& text);

}  // namespace otec
