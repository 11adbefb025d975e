// Earth and orbit constants, SI, units in the names. The time constants (kSecondsPerDay, kJ2000Jd,
// kTtMinusTai_s) are core/time's, included here for the code that uses both.
#pragma once

#include "core/math/angles.hpp"
#include "core/time/time_constants.hpp"

namespace vizir {

/// Earth's gravitational parameter, m^3/s^2 (WGS-84 / EGM96 value, brief of the orbit branch).
constexpr double kEarthMu_m3_s2 = 3.986004418e14;
/// Second zonal harmonic, unnormalised (EGM2008 value; brief of the orbit branch).
constexpr double kEarthJ2 = 1.08262668e-3;
/// Reference radius of the J2 term (WGS-84 equatorial radius), m.
constexpr double kEarthJ2Radius_m = 6378137.0;
/// Earth's angular velocity about ITRF Z used for velocity/acceleration transport
/// (doc/formats.md §1.3: IERS nominal value), rad/s.
constexpr double kEarthRate_rad_s = 7.2921158553e-5;
/// Mean rate of the Sun in right ascension: 2 pi per tropical year (365.2421897 d), rad/s.
/// The nodal rate a sun-synchronous orbit must have.
constexpr double kSunSynchronousNodeRate_rad_s = 1.990968719e-7;

}  // namespace vizir
