// The ECI (GCRF) state at the epoch from the scenario's OrbitSpec (doc/formats.md §2.3).
//  - circular: radius a = Re + altitude, Re the equatorial radius of the mission's ellipsoid;
//    inclination, RAAN (right ascension in GCRF), argument of latitude u; e = 0.
//  - keplerian: a_km, e, i, RAAN, arg perigee, true anomaly (Vallado algorithm 9).
//  - sun_synchronous: circular at Re + altitude; inclination from the J2 nodal-regression
//    condition (Vallado 4th ed. §9.6, secular J2 rate: dRAAN/dt = -3/2 n J2 (R_J2/p)^2 cos i) set equal to
//    the Sun's mean rate 1.990968719e-7 rad/s; RAAN = RA of the Sun at the epoch
//    + (ltan_h - 12) * 15 deg (local time of the node = 12 h + (RAAN - RA_sun) / 15 deg/h).
// mu = 3.986004418e14, J2 = 1.08262668e-3, R_J2 = 6378137 m (core/earth/constants.hpp) for all
// ellipsoids: the ellipsoid only sets the altitude reference.
// Note: these are osculating elements at the epoch, referred to GCRF axes; the J2 propagator
// acts about the true pole (CIP), tilted ~0.1-0.2 deg from GCRF Z in the 2020s.
#pragma once

#include "core/earth/geodetic_types.hpp"
#include "core/frames/state.hpp"
#include "core/orbit/orbit_spec.hpp"
#include "core/time/time_scales.hpp"

namespace vizir {

/// cos i that makes the J2 nodal rate of a circular orbit of radius a_m the Sun's mean rate:
/// below -1 where J2 is too weak for any sun-synchronous orbit (the validator's test too).
double sunSynchronousCosInclination(double a_m);

/// Inclination of a circular sun-synchronous orbit of radius a_m, rad (> 90 deg). Throws
/// NoSolutionError when none exists (a > ~12350 km).
double sunSynchronousInclination_rad(double a_m);

/// Nodal regression rate of the J2 secular theory, rad/s: -3/2 n J2 (R/p)^2 cos i.
double j2NodalRate_rad_s(double a_m, double e, double i_rad);

/// Equatorial radius of an ellipsoid kind, m.
double equatorialRadius_m(EllipsoidKind kind);

/// The analytic kinds only (circular, keplerian, sun_synchronous; tle and ephemeris orbits are
/// made by makeEphemeris). Throws InputError for out-of-range values (altitude <= -Re, e outside
/// [0, 1), ...) and for the other kinds.
StateEci initialStateEci(const OrbitSpec& spec, const MissionClock& clock,
                         EllipsoidKind ellipsoid = EllipsoidKind::Wgs84);

}  // namespace vizir
