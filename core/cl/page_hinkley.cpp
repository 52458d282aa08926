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
  if (s.up < s.up_min) s.up_min = s.up, s.up_min_at = s.count;
  s.down += x - s.mean + delta_;
  if (s.down > s.down_max) s.down_max = s.down, s.down_max_at = s.count;
  const bool rise = s.up - s.up_min > threshold_, fall = s.down_max - s.down > threshold_;
  const bool quiet = s.since_alarm >= 0 && s.since_alarm < min_gap_;
  if (!(rise || fall) || quiet) return false;
  change_lag_ = s.count - (rise ? s.up_min_at : s.down_max_at);
  s = PageHinkleyState{};
  s.since_alarm = 0;
  return true;
}

}  // namespace otec
