// The orbit at the epoch as the scenario gives it (doc/formats.md §2 "orbit"), in the file's units.
// It lives with the orbit code that reads it (initial_state, make_ephemeris); the scenario
// (core/mission/mission.hpp) holds one.
#pragma once

#include <string>

namespace vizir {

enum class OrbitKind { Circular, Keplerian, SunSynchronous, Tle, Ephemeris };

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
  // "perturbations": ["j2"] (default) or [] for two-body (circular, keplerian, sun_synchronous)
  bool j2 = true;
  // tle: the two lines of a NORAD two-line element set, propagated by SGP4 (core/orbit/tle.hpp)
  std::string tle_line1, tle_line2;
  // ephemeris: a CCSDS OEM or telemetry CSV, as written in the file (relative to base_dir)
  std::string ephemeris_file;
  /// Not a key: the folder a relative ephemeris_file is read from, the scenario file's (set by
  /// loadMission); empty: the working directory.
  std::string base_dir;
};

/// ephemeris_file as the program opens it: as written when absolute or base_dir is empty, else
/// base_dir/ephemeris_file.
std::string ephemerisPath(const OrbitSpec& o);

}  // namespace vizir
