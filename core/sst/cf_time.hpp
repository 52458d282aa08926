#pragma once
// CF-convention time coordinates ("days since 1981-01-01", "hours since 0000-01-01 00:00:00")
// decoded to calendar dates, for the calendars CF names.
#include <string>

namespace otec {

struct CalendarDate {
  int year = 0;
  int month = 1;                                          // 1..12
  int day = 1;                                            // 1..31
  auto operator<=>(const CalendarDate&) const = default;  // NOLINT(modernize-use-nullptr): clang-tidy 14 bug
};

std::string to_iso(const CalendarDate& date);          // "YYYY-MM-DD" (year zero-padded to 4)
CalendarDate parse_iso_date(const std::string& text);  // "1990-01-01"; throws std::invalid_argument

enum class Calendar { gregorian, noleap, all_leap, day360 };

// Parsed `units` and `calendar` attributes of a time coordinate.
class CfTimeAxis {
 public:
  // Throws std::invalid_argument with a message naming what is not understood.
  CfTimeAxis(const std::string& units, const std::string& calendar);
  CalendarDate decode(double value) const;

 private:
  double seconds_per_unit_ = 86400.0;
  Calendar calendar_ = Calendar::gregorian;
  long long origin_day_ = 0;     // origin as a day number of calendar_
  double origin_seconds_ = 0.0;  // time of day of the origin
};

}  // namespace otec
