#include "core/cl/page_hinkley.hpp"

#include <algorithm>

namespace otec {

bool PageHinkley::observe(double x) {
  PageHinkleyState& s = state_;
  if (s.since_alarm >= 0) ++s.since_alarm;
  ++s.count;
  s.mean += (x - s.mean) / static_cast<double>(s.count);
  // Page (1954), Hinkley (1971): the cumulative deviation from the running mean, less the
  // tolerated drift δ, against its running extreme; two one-sided tests for a rise and a fall.
  s.up += x - s.mean - delta_;
  s.up_min = std::min(s.up_min, s.up);
  s.down += x - s.mean + delta_;
  s.down_max = std::max(s.down_max, s.down);
  const bool changed = s.up - s.up_min > threshold_ || s.down_max - s.down > threshold_;
  const bool quiet = s.since_alarm >= 0 && s.since_alarm < min_gap_;
  if (!changed || quiet) return false;
  s = PageHinkleyState{};
  s.since_alarm = 0;
  return true;
}

}  // namespace otec
