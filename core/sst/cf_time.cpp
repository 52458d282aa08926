#include "core/sst/cf_time.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace otec {
namespace {

constexpr std::array<int, 12> kNoLeapMonthDays = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
constexpr std::array<int, 12> kAllLeapMonthDays = {31, 29, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

double seconds_per(const std::string& unit) {
  const std::string u = lower(unit);
  if (u == "second" || u == "seconds" || u == "sec" || u == "secs" || u == "s") return 1.0;
  if (u == "minute" || u == "minutes" || u == "min" || u == "mins") return 60.0;
  if (u == "hour" || u == "hours" || u == "hr" || u == "hrs" || u == "h") return 3600.0;
  if (u == "day" || u == "days" || u == "d") return 86400.0;
  throw std::invalid_argument("time unit '" + unit + "' is not one of seconds, minutes, hours, days");
}

Calendar parse_calendar(const std::string& name) {
  const std::string c = lower(name);
  // "standard" and "gregorian" are treated as proleptic Gregorian: they differ only before 1582.
  if (c.empty() || c == "standard" || c == "gregorian" || c == "proleptic_gregorian") return Calendar::gregorian;
  if (c == "noleap" || c == "365_day") return Calendar::noleap;
  if (c == "all_leap" || c == "366_day") return Calendar::all_leap;
  if (c == "360_day") return Calendar::day360;
  throw std::invalid_argument("calendar '" + name +
                              "' is not supported (standard, gregorian, proleptic_gregorian, "
                              "noleap, 365_day, all_leap, 366_day, 360_day)");
}

long long to_day_number(Calendar calendar, const CalendarDate& d) {
  switch (calendar) {
    case Calendar::gregorian: {
      const std::chrono::year_month_day ymd{std::chrono::year(d.year),
                                            std::chrono::month(static_cast<unsigned>(d.month)),
                                            std::chrono::day(static_cast<unsigned>(d.day))};
      if (!ymd.ok()) throw std::invalid_argument("invalid date " + to_iso(d));
      return std::chrono::sys_days(ymd).time_since_epoch().count();
    }
    case Calendar::noleap:
    case Calendar::all_leap: {
      const auto& months = calendar == Calendar::noleap ? kNoLeapMonthDays : kAllLeapMonthDays;
      if (d.day > months[static_cast<std::size_t>(d.month - 1)])
        throw std::invalid_argument("invalid date " + to_iso(d));
      long long n = static_cast<long long>(d.year) * (calendar == Calendar::noleap ? 365 : 366);
      for (int m = 1; m < d.month; ++m) n += months[static_cast<std::size_t>(m - 1)];
      return n + d.day - 1;
    }
    case Calendar::day360:
      if (d.day > 30) throw std::invalid_argument("invalid date " + to_iso(d) + " in a 360_day calendar");
      return static_cast<long long>(d.year) * 360 + static_cast<long long>(d.month - 1) * 30 + d.day - 1;
  }
  return 0;
}

long long floor_div(long long a, long long b) { return a / b - ((a % b != 0) && ((a < 0) != (b < 0)) ? 1 : 0); }

CalendarDate from_day_number(Calendar calendar, long long n) {
  switch (calendar) {
    case Calendar::gregorian: {
      const std::chrono::year_month_day ymd{std::chrono::sys_days(std::chrono::days(n))};
      return {static_cast<int>(ymd.year()), static_cast<int>(static_cast<unsigned>(ymd.month())),
              static_cast<int>(static_cast<unsigned>(ymd.day()))};
    }
    case Calendar::noleap:
    case Calendar::all_leap: {
      const int year_length = calendar == Calendar::noleap ? 365 : 366;
      const auto& months = calendar == Calendar::noleap ? kNoLeapMonthDays : kAllLeapMonthDays;
      const long long year = floor_div(n, year_length);
      long long rest = n - year * year_length;
      int month = 1;
      while (rest >= months[static_cast<std::size_t>(month - 1)]) rest -= months[static_cast<std::size_t>(month++ - 1)];
      return {static_cast<int>(year), month, static_cast<int>(rest) + 1};
    }
    case Calendar::day360: {
      const long long year = floor_div(n, 360);
      const long long rest = n - year * 360;
      return {static_cast<int>(year), static_cast<int>(rest / 30) + 1, static_cast<int>(rest % 30) + 1};
    }
  }
  return {};
}

}  // namespace

std::string to_iso(const CalendarDate& date) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, date.year < 0 ? "%05d-%02d-%02d" : "%04d-%02d-%02d", date.year, date.month,
                date.day);
  return buffer;
}

CalendarDate parse_iso_date(const std::string& text) {
  CalendarDate d;
  char dash1 = 0, dash2 = 0;
  std::istringstream in(text);
  in >> d.year >> dash1 >> d.month >> dash2 >> d.day;
  if (!in || dash1 != '-' || dash2 != '-' || d.year < -9999 || d.year > 9999 || d.month < 1 || d.month > 12 ||
      d.day < 1 || d.day > 31) {
    throw std::invalid_argument("'" + text + "' is not a date of the form YYYY-MM-DD");
  }
  return d;
}

CfTimeAxis::CfTimeAxis(const std::string& units, const std::string& calendar) : calendar_(parse_calendar(calendar)) {
  std::istringstream in(units);
  std::string unit, since;
  in >> unit >> since;
  if (lower(since) != "since")
    throw std::invalid_argument("time units '" + units + "' are not of the form '<unit> since <date>'");
  seconds_per_unit_ = seconds_per(unit);
  std::string rest;
  std::getline(in, rest);
  rest.erase(0, rest.find_first_not_of(' '));
  std::replace(rest.begin(), rest.end(), 'T', ' ');
  std::istringstream origin(rest);
  std::string date_text, time_text;
  origin >> date_text >> time_text;
  CalendarDate origin_date;
  try {
    origin_date = parse_iso_date(date_text);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument("time units '" + units + "': cannot read the origin date '" + date_text + "'");
  }
  origin_day_ = to_day_number(calendar_, origin_date);
  if (!time_text.empty() && time_text != "Z" && time_text != "UTC") {
    int h = 0, m = 0;
    double s = 0;
    if (std::sscanf(time_text.c_str(), "%d:%d:%lf", &h, &m, &s) >= 2) origin_seconds_ = h * 3600.0 + m * 60.0 + s;
  }
}

CalendarDate CfTimeAxis::decode(double value) const {
  if (!std::isfinite(value)) throw std::invalid_argument("time value is not finite");
  const double seconds = value * seconds_per_unit_ + origin_seconds_;
  // Half a second of slack absorbs float rounding of values stored as float days.
  const double days = std::floor((seconds + 0.5) / 86400.0);
  // ±10^7 days (27,000 years) keeps every calendar inside std::chrono's year range.
  if (!(std::abs(days) <= 1e7)) throw std::invalid_argument("time value " + std::to_string(value) + " is out of range");
  return from_day_number(calendar_, origin_day_ + static_cast<long long>(days));
}

}  // namespace otec
