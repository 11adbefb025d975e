#include "core/time/utc_time.hpp"

#include <cmath>
#include <cstdio>
#include <erfa.h>
#include <regex>

namespace vizir {

std::optional<UtcCalendar> parseUtcIso8601(const std::string& text) {
  static const std::regex re(
      R"(^(\d{4})-(\d{2})-(\d{2})[T ](\d{2}):(\d{2}):(\d{2}(?:\.\d+)?)(Z|\+00:00|\+0000)?$)");
  std::smatch m;
  if (!std::regex_match(text, m, re)) return std::nullopt;
  UtcCalendar c;
  c.year = std::stoi(m[1]);
  c.month = std::stoi(m[2]);
  c.day = std::stoi(m[3]);
  c.hour = std::stoi(m[4]);
  c.minute = std::stoi(m[5]);
  c.second = std::stod(m[6]);
  if (c.month < 1 || c.month > 12 || c.day < 1 || c.day > 31 || c.hour > 23 || c.minute > 59 ||
      c.second >= 61.0)
    return std::nullopt;
  if (!utcToJulianDate(c)) return std::nullopt;
  return c;
}

std::optional<JulianDate2> utcToJulianDate(const UtcCalendar& c) {
  double d1 = 0, d2 = 0;
  // eraDtf2d validates the day of month and accepts a second of 60.x only on a leap-second day.
  const int status = eraDtf2d("UTC", c.year, c.month, c.day, c.hour, c.minute, c.second, &d1, &d2);
  if (status < 0 || status == 3 || status == 2) return std::nullopt;  // 2: time is after end of day
  // Re-split so that jd1 = J2000 exactly and jd2 is small.
  JulianDate2 jd;
  jd.jd1 = 2451545.0;
  jd.jd2 = (d1 - 2451545.0) + d2;
  return jd;
}

std::string formatUtcIso8601(const JulianDate2& jd_utc) {
  int ihmsf[4], iy, im, id;
  if (eraD2dtf("UTC", 6, jd_utc.jd1, jd_utc.jd2, &iy, &im, &id, ihmsf) < 0) return "invalid";
  char buf[64];
  if (iy < 0 || iy > 9999) {
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%06dZ", iy, im, id, ihmsf[0],
                  ihmsf[1], ihmsf[2], ihmsf[3]);
    return buf;
  }
  // The same text as that snprintf, digit by digit (a replay writes one per output row).
  auto put = [](char* p, int value, int width) {
    for (int k = width - 1; k >= 0; --k, value /= 10) p[k] = static_cast<char>('0' + value % 10);
  };
  std::string out = "0000-00-00T00:00:00.000000Z";
  put(&out[0], iy, 4);
  put(&out[5], im, 2);
  put(&out[8], id, 2);
  put(&out[11], ihmsf[0], 2);
  put(&out[14], ihmsf[1], 2);
  put(&out[17], ihmsf[2], 2);
  put(&out[20], ihmsf[3], 6);
  return out;
}

JulianDate2 addSeconds(const JulianDate2& jd, double seconds) {
  return JulianDate2{jd.jd1, jd.jd2 + seconds / 86400.0};
}

}  // namespace vizir
