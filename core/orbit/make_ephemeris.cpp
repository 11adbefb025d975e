#include "core/orbit/make_ephemeris.hpp"

#include "core/earth/constants.hpp"
#include "core/frames/earth_rotation.hpp"
#include "core/orbit/initial_state.hpp"
#include "core/orbit/file_ephemeris.hpp"
#include "core/orbit/kepler_ephemeris.hpp"
#include "core/orbit/numerical_ephemeris.hpp"
#include "core/orbit/tle_ephemeris.hpp"

namespace vizir {

std::unique_ptr<Ephemeris> makeEphemeris(const OrbitSpec& spec, const MissionClock& clock,
                                         double t0_s, double t1_s, EllipsoidKind ellipsoid) {
  if (spec.kind == OrbitKind::Tle) {
    try {
      return std::make_unique<TleEphemeris>(parseTle(spec.tle_line1, spec.tle_line2), clock, t0_s, t1_s);
    } catch (const TleError& e) {  // validation reports these; a Mission built in memory may not be
      throw InputError("/orbit/tle_line" + std::to_string(e.line()) + ": column " +
                       std::to_string(e.column()) + ": " + e.problem());
    }
  }
  if (spec.kind == OrbitKind::Ephemeris) return std::make_unique<FileEphemeris>(ephemerisPath(spec), clock);
  const StateEci s0 = initialStateEci(spec, clock, ellipsoid);
  if (!spec.j2) return std::make_unique<KeplerEphemeris>(s0, 0.0, kEarthMu_m3_s2);
  GravityJ2 g{kEarthMu_m3_s2, kEarthJ2, kEarthJ2Radius_m, earthPoleEci(clock.tt(0.0))};
  return std::make_unique<NumericalEphemeris>(s0, g, t0_s, t1_s);
}

}  // namespace vizir
