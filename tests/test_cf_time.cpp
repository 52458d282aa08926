#include <catch2/catch.hpp>

#include "core/sst/cf_time.hpp"

using otec::CalendarDate;
using otec::CfTimeAxis;

TEST_CASE("CF time: Gregorian units in days, hours and seconds", "[sst][time]") {
  CHECK(CfTimeAxis("days since 1981-01-01", "gregorian").decode(0) == CalendarDate{1981, 1, 1});
  CHECK(CfTimeAxis("days since 1981-01-01 00:00:00", "standard").decode(59) == CalendarDate{1981, 3, 1});
  CHECK(CfTimeAxis("days since 2000-01-01", "proleptic_gregorian").decode(59) == CalendarDate{2000, 2, 29});
  CHECK(CfTimeAxis("seconds since 1981-01-01 00:00:00", "").decode(86400.0 * 365) == CalendarDate{1982, 1, 1});
  CHECK(CfTimeAxis("hours since 1800-01-01T00:00:00Z", "gregorian").decode(24.0 * 31) == CalendarDate{1800, 2, 1});
  CHECK(CfTimeAxis("days since 1800-1-1 00:00:00", "gregorian").decode(73048) == CalendarDate{2000, 1, 1});
}

TEST_CASE("CF time: COADS 'hour since 0000-01-01' with year 0 as a leap year", "[sst][time]") {
  const CfTimeAxis axis("hour since 0000-01-01 00:00:00", "");
  CHECK(axis.decode(366) == CalendarDate{0, 1, 16});
  CHECK(axis.decode(1096.485) == CalendarDate{0, 2, 15});
  CHECK(axis.decode(8401.335) == CalendarDate{0, 12, 16});
  // Day 59 of year 0 is Feb 29: year 0 is divisible by 400.
  CHECK(axis.decode(59 * 24) == CalendarDate{0, 2, 29});
}

TEST_CASE("CF time: noleap, all_leap and 360_day calendars", "[sst][time]") {
  CHECK(CfTimeAxis("days since 2000-01-01", "noleap").decode(59) == CalendarDate{2000, 3, 1});
  CHECK(CfTimeAxis("days since 2000-01-01", "365_day").decode(365) == CalendarDate{2001, 1, 1});
  CHECK(CfTimeAxis("days since 2001-01-01", "all_leap").decode(59) == CalendarDate{2001, 2, 29});
  CHECK(CfTimeAxis("days since 2000-01-01", "360_day").decode(59) == CalendarDate{2000, 2, 30});
  CHECK(CfTimeAxis("days since 2000-01-01", "360_day").decode(360) == CalendarDate{2001, 1, 1});
  CHECK(CfTimeAxis("days since 2000-03-01", "noleap").decode(-1) == CalendarDate{2000, 2, 28});
}

TEST_CASE("CF time: malformed units and calendars are rejected", "[sst][time]") {
  CHECK_THROWS_WITH(CfTimeAxis("days after 2000-01-01", ""), Catch::Contains("<unit> since <date>"));
  CHECK_THROWS_WITH(CfTimeAxis("fortnights since 2000-01-01", ""), Catch::Contains("fortnights"));
  CHECK_THROWS_WITH(CfTimeAxis("days since 2000-01-01", "julian"), Catch::Contains("julian"));
  CHECK_THROWS_WITH(CfTimeAxis("days since yesterday", ""), Catch::Contains("origin date"));
}

TEST_CASE("ISO dates", "[sst][time]") {
  CHECK(otec::to_iso({0, 1, 16}) == "0000-01-16");
  CHECK(otec::parse_iso_date("1990-12-31") == CalendarDate{1990, 12, 31});
  CHECK_THROWS(otec::parse_iso_date("1990-13-01"));
  CHECK_THROWS(otec::parse_iso_date("yesterday"));
}
