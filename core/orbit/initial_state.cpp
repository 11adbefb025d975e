#include "core/orbit/initial_state.hpp"

#include <cmath>

#include "core/earth/constants.hpp"
#include "core/earth/sun.hpp"
#include "core/orbit/keplerian_elements.hpp"
#include "core/util/errors.hpp"

namespace vizir {

double j2NodalRate_rad_s(double a_m, double e, double i_rad) {
  const double n = std::sqrt(kEarthMu_m3_s2 / (a_m * a_m * a_m));
  const double p = a_m * (1.0 - e * e);
  const double k = kEarthJ2Radius_m / p;
  return -1.5 * n * kEarthJ2 * k * k * std::cos(i_rad);
}

double sunSynchronousCosInclination(double a_m) {
  const double unit_rate = -j2NodalRate_rad_s(a_m, 0.0, 0.0);  // rate for cos i = 1, negated
  return -kSunSynchronousNodeRate_rad_s / unit_rate;
}

double sunSynchronousInclination_rad(double a_m) {
  const double cos_i = sunSynchronousCosInclination(a_m);
  if (!(cos_i >= -1.0)) throw NoSolutionError("no sun-synchronous inclination at this altitude");
  return std::acos(cos_i);
}

double equatorialRadius_m(EllipsoidKind kind) {
  return kind == EllipsoidKind::Krasovsky ? 6378245.0 : 6378137.0;
}

StateEci initialStateEci(const OrbitSpec& spec, const MissionClock& clock,
                         EllipsoidKind ellipsoid) {
  const double re = equatorialRadius_m(ellipsoid);
  KeplerianElements el;
  switch (spec.kind) {
    case OrbitKind::Circular:
      el.a_m = re + spec.altitude_km * 1e3;
      el.i_rad = spec.inclination_deg * kDegToRad;
      el.raan_rad = spec.raan_deg * kDegToRad;
      el.true_anomaly_rad = spec.arg_latitude_deg * kDegToRad;  // e = 0, arg perigee 0: nu = u
      break;
    case OrbitKind::Keplerian:
      el.a_m = spec.a_km * 1e3;
      el.e = spec.e;
      el.i_rad = spec.inclination_deg * kDegToRad;
      el.raan_rad = spec.raan_deg * kDegToRad;
      el.arg_perigee_rad = spec.arg_perigee_deg * kDegToRad;
      el.true_anomaly_rad = spec.true_anomaly_deg * kDegToRad;
      break;
    case OrbitKind::SunSynchronous: {
      el.a_m = re + spec.altitude_km * 1e3;
      el.i_rad = sunSynchronousInclination_rad(el.a_m);
      const double ra_sun = sunRightAscension_rad(clock.tt(0.0));
      el.raan_rad = ra_sun + (spec.ltan_h - 12.0) * 15.0 * kDegToRad;
      el.true_anomaly_rad = spec.arg_latitude_deg * kDegToRad;
      break;
    }
    case OrbitKind::Tle:
    case OrbitKind::Ephemeris:
      throw InputError(std::string("orbit: a ") + (spec.kind == OrbitKind::Tle ? "tle" : "ephemeris") +
                       " orbit has no analytic initial state (makeEphemeris reads it)");
  }
  if (!(el.a_m * (1.0 - el.e) > 0.5 * re))
    throw InputError("orbit: perigee radius is below half the Earth's radius");
  return stateFromElements(el, kEarthMu_m3_s2);
}

}  // namespace vizir
