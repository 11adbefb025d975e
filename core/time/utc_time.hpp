// UTC instants as ISO 8601 text and as two-part Julian dates (ERFA's convention: jd1 + jd2 days,
// jd1 = 2451545.0 so jd2 stays small and keeps sub-microsecond precision, doc/formats.md §1.2).
#pragma once

#include <optional>
#include <string>

namespace vizir {

struct UtcCalendar {
  int year = 2000, month = 1, day = 1, hour = 0, minute = 0;
  double second = 0.0;  ///< may reach 60.x inside a leap second
};

/// Two-part Julian date in UTC (ERFA quasi-JD: a leap-second day is stretched, as eraDtf2d does).
struct JulianDate2 {
  double jd1 = 2451545.0;
  double jd2 = 0.0;
};

/// Parses "YYYY-MM-DDTHH:MM:SS[.fff][Z]" (a space may replace 'T'; "Z" or "+00:00" optional).
/// Returns nullopt on any syntax or range error (day of month, leap second placement).
std::optional<UtcCalendar> parseUtcIso8601(const std::string& text);

/// Calendar -> two-part JD (jd1 = 2451545.0). nullopt when ERFA rejects the date.
std::optional<JulianDate2> utcToJulianDate(const UtcCalendar& c);

/// UTC JD -> "YYYY-MM-DDTHH:MM:SS.ffffffZ" (microseconds).
std::string formatUtcIso8601(const JulianDate2& jd_utc);

/// `jd` advanced by `seconds` of UTC (not across leap seconds exactly; adequate for output
/// labels; physics uses TT through time_scales).
JulianDate2 addSeconds(const JulianDate2& jd, double seconds);

}  // namespace vizir
