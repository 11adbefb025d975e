// Absolute instants of telemetry files: epochs in UTC, TAI, TT or GPS (CCSDS TIME_SYSTEM), in
// calendar ("YYYY-MM-DDThh:mm:ss.f") or day-of-year ("YYYY-DDDThh:mm:ss.f") form (CCSDS 502.0-B-2
// §7.5.10), carried EXACTLY as TAI whole seconds + a fraction (TaiInstant), so that the elapsed
// time between two epochs is the difference of the texts, to the last digit written (a two-part
// Julian date of days since J2000 keeps only ~1.6e-7 s). TT = TAI + 32.184 s, GPS = TAI - 19 s,
// UTC -> TAI by the whole-second TAI-UTC of ERFA's eraDat (a leap second is 23:59:60).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/time/utc_time.hpp"

namespace vizir {

enum class TimeSystem { Utc, Tai, Tt, Gps };

/// "UTC", "TAI", "TT", "GPS" (case-insensitive); nullopt for anything else.
std::optional<TimeSystem> parseTimeSystem(const std::string& name);

/// A TAI instant: `whole` SI seconds since 2000-01-01T00:00:00 TAI plus `fraction` in [0, 1).
struct TaiInstant {
  int64_t whole = 0;
  double fraction = 0.0;
};

/// An epoch text in the given scale, exactly; nullopt on a syntax or range error (day of month,
/// day of year, 23:59:60 outside a leap second, a time system that has no leap second).
std::optional<TaiInstant> parseEpochExact(const std::string& text, TimeSystem scale);

/// b - a in SI seconds: whole seconds subtracted as integers, then the fractions.
double secondsBetween(const TaiInstant& a, const TaiInstant& b);

/// `a` advanced by `seconds` (kept exact when `seconds` is).
TaiInstant addSeconds(const TaiInstant& a, double seconds);

/// The two-part TAI Julian date (jd1 = J2000) of an instant, and the UTC quasi-JD.
JulianDate2 julianTai(const TaiInstant& t);
JulianDate2 utcOf(const TaiInstant& t);

/// The instant of a UTC quasi-JD, its calendar rounded to the nanosecond (a JulianDate2 holds
/// ~1.6e-7 s: a scenario epoch written to the second comes back exact).
std::optional<TaiInstant> instantOfUtc(const JulianDate2& utc);

/// "YYYY-MM-DDThh:mm:ss[.f][Z]" in the given scale -> TAI two-part JD; nullopt on an error.
std::optional<JulianDate2> parseEpochAsTai(const std::string& text, TimeSystem scale);

/// TAI of a UTC instant (quasi-JD as utc_time.hpp builds it).
JulianDate2 taiFromUtc(const JulianDate2& utc);
/// UTC quasi-JD of a TAI instant.
JulianDate2 utcFromTai(const JulianDate2& tai);

/// b - a in SI seconds (both TAI two-part JDs).
double secondsBetween(const JulianDate2& a, const JulianDate2& b);

/// A UTC quasi-JD as CCSDS epoch text "YYYY-MM-DDThh:mm:ss.fffffffff" (nanoseconds, no Z).
std::string formatCcsdsEpochUtc(const JulianDate2& utc);
/// An instant as that UTC text, exact to the nanosecond (the JD split day + day fraction keeps
/// 1e-11 s).
std::string formatCcsdsEpochUtc(const TaiInstant& t);

}  // namespace vizir
