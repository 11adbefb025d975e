// Time constants, SI, units in the names. core/time depends on nothing above it; the Earth's
// constants (core/earth/constants.hpp) include these.
#pragma once

namespace vizir {

constexpr double kSecondsPerDay = 86400.0;
/// TT - TAI, s (IAU definition).
constexpr double kTtMinusTai_s = 32.184;
/// ERFA's preferred first part of a two-part Julian date (doc/formats.md §1.2).
constexpr double kJ2000Jd = 2451545.0;

}  // namespace vizir
