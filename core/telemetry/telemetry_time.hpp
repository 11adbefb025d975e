// Absolute instants of telemetry files: epochs in UTC, TAI, TT or GPS (CCSDS TIME_SYSTEM) as
// two-part TAI Julian dates (jd1 = J2000), and elapsed SI seconds between them.
// TT = TAI + 32.184 s, GPS = TAI - 19 s, UTC -> TAI by ERFA eraUtctai (leap seconds from eraDat).
#pragma once

#include <optional>
#include <string>

#include "core/time/utc_time.hpp"

namespace vizir {

enum class TimeSystem { Utc, Tai, Tt, Gps };

/// "UTC", "TAI", "TT", "GPS" (case-insensitive); nullopt for anything else.
std::optional<TimeSystem> parseTimeSystem(const std::string& name);

/// "YYYY-MM-DDThh:mm:ss[.f][Z]" in the given scale -> TAI; nullopt on a syntax or range error.
std::optional<JulianDate2> parseEpochAsTai(const std::string& text, TimeSystem scale);

/// TAI of a UTC instant (quasi-JD as utc_time.hpp builds it).
JulianDate2 taiFromUtc(const JulianDate2& utc);
/// UTC quasi-JD of a TAI instant.
JulianDate2 utcFromTai(const JulianDate2& tai);

/// b - a in SI seconds (both TAI two-part JDs).
double secondsBetween(const JulianDate2& a, const JulianDate2& b);

/// A UTC quasi-JD as CCSDS epoch text "YYYY-MM-DDThh:mm:ss.fffffffff" (nanoseconds, no Z).
std::string formatCcsdsEpochUtc(const JulianDate2& utc);

}  // namespace vizir
