#include "app/run_options.hpp"

#include <algorithm>
#include <charconv>
#include <sstream>

#include "core/common/errors.hpp"
#include "core/common/format.hpp"

namespace otec::app {
namespace {

bool parse_int(const std::string& s, int& value) {
  const auto* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, value);
  return ec == std::errc() && ptr == end && !s.empty();
}

}  // namespace

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

std::vector<int> parse_seeds(const std::string& text) {
  const std::string usage = "--seeds " + text + ": expected a range like 42-46 or a list like 42,43 of seeds >= 0";
  std::vector<int> seeds;
  if (text.empty()) throw InputError(usage);
  const auto dash = text.find('-');
  if (dash != std::string::npos && text.find(',') == std::string::npos) {
    int first = 0, last = 0;
    if (!parse_int(text.substr(0, dash), first) || !parse_int(text.substr(dash + 1), last) || first < 0 ||
        last < first) {
      throw InputError(usage);
    }
    for (int s = first; s <= last; ++s) seeds.push_back(s);
    return seeds;
  }
  for (const auto& item : split_list(text)) {
    int s = 0;
    if (!parse_int(item, s) || s < 0) throw InputError(usage);
    seeds.push_back(s);
  }
  return seeds;
}

std::vector<std::string> parse_methods(const std::string& text, const std::vector<std::string>& known) {
  std::vector<std::string> methods = split_list(text);
  if (methods.empty()) throw InputError("--methods: expected a list like " + join(known, ","));
  for (const auto& m : methods) {
    if (std::find(known.begin(), known.end(), m) == known.end()) {
      throw InputError("--methods: unknown method '" + m + "' (known: " + join(known, ", ") + ")");
    }
  }
  return methods;
}

}  // namespace otec::app
