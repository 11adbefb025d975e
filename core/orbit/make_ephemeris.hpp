// The mission's ephemeris from its OrbitSpec (the one place the orbit kind is dispatched):
//  - circular, keplerian, sun_synchronous: NumericalEphemeris with J2 about the CIP of the epoch
//    when spec.j2 (the default "perturbations": ["j2"]), else the analytic KeplerEphemeris;
//  - tle: TleEphemeris (SGP4/SDP4, TEME -> GCRF);
//  - ephemeris: FileEphemeris (an OEM or telemetry CSV, interpolated as the replay does).
#pragma once

#include <memory>

#include "core/earth/geodetic_types.hpp"
#include "core/orbit/ephemeris.hpp"
#include "core/orbit/orbit_spec.hpp"
#include "core/time/time_scales.hpp"

namespace vizir {

/// [t0_s, t1_s]: the span the caller will sample (the J2 integrator covers it plus 60 s each
/// side; the Kepler and TLE ephemerides are valid everywhere, a file over its own span). Throws
/// InputError for a file that does not read, NoSolutionError for a TLE SGP4 cannot start from.
std::unique_ptr<Ephemeris> makeEphemeris(const OrbitSpec& spec, const MissionClock& clock,
                                         double t0_s, double t1_s,
                                         EllipsoidKind ellipsoid = EllipsoidKind::Wgs84);

}  // namespace vizir
