#include "core/telemetry/telemetry_time.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <erfa.h>

#include "core/earth/constants.hpp"

namespace vizir {
namespace {
JulianDate2 resplit(double d1, double d2) { return JulianDate2{kJ2000Jd, (d1 - kJ2000Jd) + d2}; }
}  // namespace

std::optional<TimeSystem> parseTimeSystem(const std::string& name) {
  std::string u = name;
  std::transform(u.begin(), u.end(), u.begin(), [](unsigned char c) { return std::toupper(c); });
  if (u == "UTC") return TimeSystem::Utc;
  if (u == "TAI") return TimeSystem::Tai;
  if (u == "TT") return TimeSystem::Tt;
  if (u == "GPS") return TimeSystem::Gps;
  return std::nullopt;
}

std::optional<JulianDate2> parseEpochAsTai(const std::string& text, TimeSystem scale) {
  if (scale == TimeSystem::Utc) {
    const auto c = parseUtcIso8601(text);
    if (!c) return std::nullopt;
    const auto jd = utcToJulianDate(*c);
    if (!jd) return std::nullopt;
    return taiFromUtc(*jd);
  }
  // Same calendar syntax; a uniform scale has no leap seconds (second < 60).
  const auto c = parseUtcIso8601(text);
  if (!c || c->second >= 60.0) return std::nullopt;
  double d1 = 0, d2 = 0;
  if (eraDtf2d("TAI", c->year, c->month, c->day, c->hour, c->minute, c->second, &d1, &d2) != 0)
    return std::nullopt;
  JulianDate2 jd = resplit(d1, d2);
  if (scale == TimeSystem::Tt) jd.jd2 -= kTtMinusTai_s / kSecondsPerDay;
  if (scale == TimeSystem::Gps) jd.jd2 += 19.0 / kSecondsPerDay;
  return jd;
}

JulianDate2 taiFromUtc(const JulianDate2& utc) {
  double a1 = 0, a2 = 0;
  eraUtctai(utc.jd1, utc.jd2, &a1, &a2);
  return resplit(a1, a2);
}

JulianDate2 utcFromTai(const JulianDate2& tai) {
  double u1 = 0, u2 = 0;
  eraTaiutc(tai.jd1, tai.jd2, &u1, &u2);
  return resplit(u1, u2);
}

double secondsBetween(const JulianDate2& a, const JulianDate2& b) {
  return ((b.jd1 - a.jd1) + (b.jd2 - a.jd2)) * kSecondsPerDay;
}

std::string formatCcsdsEpochUtc(const JulianDate2& utc) {
  int ihmsf[4], iy, im, id;
  if (eraD2dtf("UTC", 9, utc.jd1, utc.jd2, &iy, &im, &id, ihmsf) < 0) return "invalid";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%09d", iy, im, id, ihmsf[0],
                ihmsf[1], ihmsf[2], ihmsf[3]);
  return buf;
}

}  // namespace vizir
