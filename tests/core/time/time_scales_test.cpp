#include "core/time/time_scales.hpp"

#include <erfa.h>
#include <gtest/gtest.h>

namespace vizir {
namespace {

MissionClock clockAt(const char* iso) { return MissionClock(*utcToJulianDate(*parseUtcIso8601(iso))); }

double secondsBetween(const JulianDate2& a, const JulianDate2& b) {
  return ((a.jd1 - b.jd1) + (a.jd2 - b.jd2)) * 86400.0;
}

TEST(MissionClock, TtMinusUtcIs69_184sIn2026) {  // TAI-UTC = 37 s since 2017-01-01 (IERS C)
  const MissionClock c = clockAt("2026-03-20T10:00:00Z");
  EXPECT_NEAR(secondsBetween(c.tt(0.0), c.utc(0.0)), 69.184, 1e-6);
  EXPECT_NEAR(secondsBetween(c.tt(5000.0), c.utc(5000.0)), 69.184, 1e-6);
  EXPECT_DOUBLE_EQ(c.taiMinusUtc_s(0.0), 37.0);
  EXPECT_EQ(c.tt(0.0).jd1, 2451545.0);
  EXPECT_NEAR(secondsBetween(c.ut1(100.0), c.utc(100.0)), 0.0, 1e-6);
}

TEST(MissionClock, MatchesErfaChainAtEpoch) {
  const JulianDate2 e = *utcToJulianDate(*parseUtcIso8601("2026-03-20T10:00:00Z"));
  const MissionClock c(e);
  double a1, a2, t1, t2;
  eraUtctai(e.jd1, e.jd2, &a1, &a2);
  eraTaitt(a1, a2, &t1, &t2);
  EXPECT_NEAR(secondsBetween(c.tt(0.0), JulianDate2{t1, t2}), 0.0, 1e-6);
}

// 2016-12-31T23:59:60 was a leap second (IERS Bulletin C 52): TAI-UTC went 36 -> 37 s.
TEST(MissionClock, LeapSecondInsideTheSpan) {
  const MissionClock c = clockAt("2016-12-31T23:59:00Z");
  EXPECT_DOUBLE_EQ(c.taiMinusUtc_s(0.0), 36.0);
  // 61 SI seconds after 23:59:00 comes 00:00:00 on Jan 1 (the minute had 61 seconds).
  EXPECT_EQ(formatUtcIso8601(c.utc(61.0)), "2017-01-01T00:00:00.000000Z");
  EXPECT_EQ(formatUtcIso8601(c.utc(60.5)), "2016-12-31T23:59:60.500000Z");
  EXPECT_EQ(formatUtcIso8601(c.utc(59.0)), "2016-12-31T23:59:59.000000Z");
  EXPECT_DOUBLE_EQ(c.taiMinusUtc_s(120.0), 37.0);
  // TT is uniform: exactly 3600 s apart for 3600 s of t.
  EXPECT_NEAR(secondsBetween(c.tt(3600.0), c.tt(0.0)), 3600.0, 1e-6);
  EXPECT_NEAR(secondsBetween(c.tt(120.0), c.utc(120.0)), 69.184, 1e-6);
  // On the leap day the UTC quasi-JD is stretched (86401 s a day), so compare with UT1 there.
  EXPECT_NEAR(secondsBetween(c.tt(0.0), c.ut1(0.0)), 68.184, 1e-6);
  // UT1 = UTC (dut1 = 0), as eraUtcut1 has it, on both sides.
  double u1, u2;
  const JulianDate2 utc = c.utc(120.0);
  eraUtcut1(utc.jd1, utc.jd2, 0.0, &u1, &u2);
  EXPECT_NEAR(secondsBetween(c.ut1(120.0), JulianDate2{u1, u2}), 0.0, 1e-6);
}

TEST(MissionClock, EpochOnALeapDayAndFastPathAgree) {
  // Epoch on the leap day itself (quasi-JD stretched): the general path must be used.
  const MissionClock c = clockAt("2016-12-31T12:00:00Z");
  EXPECT_EQ(formatUtcIso8601(c.utc(43200.0)), "2016-12-31T23:59:60.000000Z");
  EXPECT_EQ(formatUtcIso8601(c.utc(43201.0)), "2017-01-01T00:00:00.000000Z");
  // Clock a month before: fast path for the first days, general after; continuous TT - UT1.
  const MissionClock d = clockAt("2016-12-01T00:00:00Z");
  for (double t : {0.0, 86400.0 * 29.0, 86400.0 * 29.99, 86400.0 * 30.5}) {
    EXPECT_NEAR(secondsBetween(d.tt(t), d.ut1(t)), 68.184, 1e-6) << t;
  }
  EXPECT_NEAR(secondsBetween(d.tt(86400.0 * 31 + 10), d.ut1(86400.0 * 31 + 10)), 69.184, 1e-6);
}

}  // namespace
}  // namespace vizir
