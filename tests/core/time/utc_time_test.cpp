#include "core/time/utc_time.hpp"

#include <gtest/gtest.h>

namespace vizir {

TEST(UtcTime, ParsesIsoWithAndWithoutZone) {
  auto c = parseUtcIso8601("2026-03-20T10:00:00Z");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->year, 2026);
  EXPECT_EQ(c->hour, 10);
  EXPECT_TRUE(parseUtcIso8601("2026-03-20 10:00:00.125"));
  EXPECT_DOUBLE_EQ(parseUtcIso8601("2026-03-20T10:00:07.25Z")->second, 7.25);
}

TEST(UtcTime, RejectsImpossibleDates) {
  EXPECT_FALSE(parseUtcIso8601("2026-02-30T00:00:00Z"));
  EXPECT_FALSE(parseUtcIso8601("2026-13-01T00:00:00Z"));
  EXPECT_FALSE(parseUtcIso8601("2026-03-20T24:00:00Z"));
  EXPECT_FALSE(parseUtcIso8601("2026-03-20T10:00:60Z"));  // not a leap-second day
  EXPECT_FALSE(parseUtcIso8601("20260320T100000Z"));
  EXPECT_FALSE(parseUtcIso8601(""));
}

TEST(UtcTime, AcceptsARealLeapSecond) {
  EXPECT_TRUE(parseUtcIso8601("2016-12-31T23:59:60.5Z"));
}

TEST(UtcTime, J2000NoonIsJd2451545) {
  auto jd = utcToJulianDate(*parseUtcIso8601("2000-01-01T12:00:00Z"));
  ASSERT_TRUE(jd);
  EXPECT_EQ(jd->jd1, 2451545.0);
  EXPECT_NEAR(jd->jd2, 0.0, 1e-12);
}

TEST(UtcTime, FormatRoundTripsToTheMicrosecond) {
  auto jd = utcToJulianDate(*parseUtcIso8601("2026-03-20T10:00:00Z"));
  EXPECT_EQ(formatUtcIso8601(addSeconds(*jd, 535.25)), "2026-03-20T10:08:55.250000Z");
}

}  // namespace vizir
