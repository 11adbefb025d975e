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
/// The nodal rate a sun-synchronous orbit must have, rad/s: the figure commonly published for
/// sun-synchronous design (one turn in 365.2596 d, the anomalistic year). The tropical year's
/// 1.99106e-7 or the sidereal year's 1.99099e-7 differ by < 5e-5 of it: 4e-4 deg of inclination
/// at 600 km, well inside what J2-only design means.
constexpr double kSunSynchronousNodeRate_rad_s = 1.990968719e-7;

}  // namespace vizir
