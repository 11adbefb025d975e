#include "core/telemetry/telemetry_time.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <erfa.h>

#include "core/earth/constants.hpp"

namespace vizir {
namespace {

constexpr int64_t kMjdJ2000Midnight = 51544;  // 2000-01-01T00:00:00
constexpr int64_t kDay_s = 86400;

JulianDate2 resplit(double d1, double d2) { return JulianDate2{kJ2000Jd, (d1 - kJ2000Jd) + d2}; }

TaiInstant normalised(int64_t whole, double fraction) {
  const double f = std::floor(fraction);
  return TaiInstant{whole + static_cast<int64_t>(f), fraction - f};
}

/// Reads exactly n digits at p (advancing it); -1 when they are not all digits.
int digits(const char*& p, int n) {
  int v = 0;
  for (int i = 0; i < n; ++i, ++p) {
    if (!std::isdigit(static_cast<unsigned char>(*p))) return -1;
    v = v * 10 + (*p - '0');
  }
  return v;
}

bool leapYear(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

/// TAI - UTC on the UTC day `mjd` at day fraction fd (eraDat; whole seconds from 1972).
std::optional<double> taiMinusUtc(int64_t mjd, double fd) {
  int y, m, d;
  double f;
  if (eraJd2cal(2400000.5, static_cast<double>(mjd), &y, &m, &d, &f) != 0) return std::nullopt;
  double dat = 0.0;
  if (eraDat(y, m, d, fd, &dat) < 0) return std::nullopt;
  return dat;
}

/// The instant of a calendar day (as MJD) and time of day in `scale`.
std::optional<TaiInstant> instant(int64_t mjd, int h, int mi, int s, double frac, TimeSystem scale) {
  if (h > 23 || mi > 59 || s > 60 || !(frac >= 0.0 && frac < 1.0)) return std::nullopt;
  if (s == 60) {  // only the leap second of a UTC day that has one
    if (scale != TimeSystem::Utc || h != 23 || mi != 59) return std::nullopt;
    const auto today = taiMinusUtc(mjd, 0.0), next = taiMinusUtc(mjd + 1, 0.0);
    if (!today || !next || *next - *today < 0.5) return std::nullopt;
  }
  const int64_t sod = h * 3600 + mi * 60 + s;
  const int64_t whole = (mjd - kMjdJ2000Midnight) * kDay_s + sod;
  switch (scale) {
    case TimeSystem::Tai:
      return TaiInstant{whole, frac};
    case TimeSystem::Tt:  // TAI = TT - 32.184 s
      return normalised(whole - 32, frac - (kTtMinusTai_s - 32.0));
    case TimeSystem::Gps:  // TAI = GPS + 19 s
      return TaiInstant{whole + 19, frac};
    case TimeSystem::Utc: {
      const auto dat = taiMinusUtc(mjd, std::min(sod, kDay_s - 1) / static_cast<double>(kDay_s));
      if (!dat) return std::nullopt;
      const double whole_dat = std::floor(*dat);  // pre-1972: a fractional TAI-UTC
      return normalised(whole + static_cast<int64_t>(whole_dat), frac + (*dat - whole_dat));
    }
  }
  return std::nullopt;
}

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

std::optional<TaiInstant> parseEpochExact(const std::string& text, TimeSystem scale) {
  const char* p = text.c_str();
  const int y = digits(p, 4);
  if (y < 0 || *p++ != '-') return std::nullopt;
  const char* after_dash = p;
  int64_t mjd = 0;
  int n = 0;
  while (std::isdigit(static_cast<unsigned char>(after_dash[n]))) ++n;
  double djm0 = 0, djm = 0;
  if (n == 3) {  // day of year
    const int doy = digits(p, 3);
    if (doy < 1 || doy > (leapYear(y) ? 366 : 365) || eraCal2jd(y, 1, 1, &djm0, &djm) != 0) return std::nullopt;
    mjd = static_cast<int64_t>(djm) + doy - 1;
  } else if (n == 2) {
    const int m = digits(p, 2);
    if (*p++ != '-') return std::nullopt;
    const int d = digits(p, 2);
    if (m < 1 || d < 1 || eraCal2jd(y, m, d, &djm0, &djm) != 0) return std::nullopt;
    mjd = static_cast<int64_t>(djm);
  } else {
    return std::nullopt;
  }
  if (*p != 'T' && *p != ' ') return std::nullopt;
  ++p;
  const int h = digits(p, 2);
  if (h < 0 || *p++ != ':') return std::nullopt;
  const int mi = digits(p, 2);
  if (mi < 0 || *p++ != ':') return std::nullopt;
  const int s = digits(p, 2);
  if (s < 0) return std::nullopt;
  double frac = 0.0;
  if (*p == '.') {
    const char* b = p;
    ++p;
    while (std::isdigit(static_cast<unsigned char>(*p))) ++p;
    if (p - b > 1) frac = std::strtod(std::string(b, p).c_str(), nullptr);  // "0.fff" exactly rounded
  }
  const std::string zone(p);
  if (!zone.empty() && zone != "Z" && zone != "+00:00" && zone != "+0000") return std::nullopt;
  return instant(mjd, h, mi, s, frac, scale);
}

double secondsBetween(const TaiInstant& a, const TaiInstant& b) {
  return static_cast<double>(b.whole - a.whole) + (b.fraction - a.fraction);
}

TaiInstant addSeconds(const TaiInstant& a, double seconds) {
  const double w = std::floor(seconds);
  return normalised(a.whole + static_cast<int64_t>(w), a.fraction + (seconds - w));
}

JulianDate2 julianTai(const TaiInstant& t) {
  // jd1 = J2000 = 2000-01-01T12:00:00: 43200 s after the instants' origin.
  return JulianDate2{kJ2000Jd, (static_cast<double>(t.whole - kDay_s / 2) + t.fraction) / kSecondsPerDay};
}

JulianDate2 utcOf(const TaiInstant& t) { return utcFromTai(julianTai(t)); }

std::optional<TaiInstant> instantOfUtc(const JulianDate2& utc) {
  int ihmsf[4], iy, im, id;
  if (eraD2dtf("UTC", 9, utc.jd1, utc.jd2, &iy, &im, &id, ihmsf) < 0) return std::nullopt;
  double djm0 = 0, djm = 0;
  if (eraCal2jd(iy, im, id, &djm0, &djm) != 0) return std::nullopt;
  return instant(static_cast<int64_t>(djm), ihmsf[0], ihmsf[1], ihmsf[2], ihmsf[3] * 1e-9, TimeSystem::Utc);
}

std::optional<JulianDate2> parseEpochAsTai(const std::string& text, TimeSystem scale) {
  const auto t = parseEpochExact(text, scale);
  if (!t) return std::nullopt;
  return julianTai(*t);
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

std::string formatCcsdsEpochUtc(const TaiInstant& t) {
  const int64_t days = t.whole >= 0 ? t.whole / kDay_s : -((-t.whole + kDay_s - 1) / kDay_s);
  const double tai1 = 2451544.5 + static_cast<double>(days);
  const double tai2 = (static_cast<double>(t.whole - days * kDay_s) + t.fraction) / kSecondsPerDay;
  double u1 = 0, u2 = 0;
  if (eraTaiutc(tai1, tai2, &u1, &u2) < 0) return "invalid";
  return formatCcsdsEpochUtc(JulianDate2{u1, u2});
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
