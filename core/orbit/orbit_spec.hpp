// The orbit at the epoch as the scenario gives it (interfaces.md "orbit"), in the file's units.
// It lives with the orbit code that reads it (initial_state, make_ephemeris); the scenario
// (core/mission/mission.hpp) holds one.
#pragma once

namespace vizir {

enum class OrbitKind { Circular, Keplerian, SunSynchronous };

/// Orbit at the scenario epoch. Angles are referred to ECI (GCRF): `raan_deg` is the right
/// ascension of the ascending node, not its Greenwich longitude.
struct OrbitSpec {
  OrbitKind kind = OrbitKind::Circular;
  // circular and sun_synchronous
  double altitude_km = 600.0;
  double arg_latitude_deg = 0.0;
  // circular and keplerian
  double inclination_deg = 97.8;
  double raan_deg = 0.0;
  // keplerian
  double a_km = 6978.137;
  double e = 0.0;
  double arg_perigee_deg = 0.0;
  double true_anomaly_deg = 0.0;
  // sun_synchronous: local time of the ascending node, hours
  double ltan_h = 10.5;
  // "perturbations": ["j2"] (default) or [] for two-body
  bool j2 = true;
};

}  // namespace vizir
