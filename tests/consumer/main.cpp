// Uses the installed core as a consumer would: reads a scenario (the scenario layer), computes
// the epoch state of its sun-synchronous orbit (geometry: ERFA time scales, the J2 condition) and
// a point of the Krasovsky ellipsoid (GeographicLib), and checks them against figures computed
// here independently. Exit 0 when they agree.
#include <cmath>
#include <cstdio>

#include "core/earth/ellipsoid.hpp"
#include "vizir/core/mission/mission_json.hpp"  // the package's own spelling
#include "core/orbit/initial_state.hpp"
#include "core/time/time_scales.hpp"
#include "core/time/utc_time.hpp"

namespace {

bool check(bool ok, const char* what) {
  if (!ok) std::fprintf(stderr, "vizir consumer: %s\n", what);
  return ok;
}

}  // namespace

int main() {
  using namespace vizir;
  const Mission m = parseMission(R"({"format": "vizir-scenario/1",
    "epoch_utc": "2026-03-20T10:00:00Z",
    "orbit": {"kind": "sun_synchronous", "altitude_km": 650, "ltan_h": 10.5}})",
                                 "consumer.json");
  const MissionClock clock(*utcToJulianDate(*parseUtcIso8601(m.epoch_utc)));
  const StateEci s = initialStateEci(m.orbit, clock, m.ellipsoid);

  // Sun-synchronous circular orbit (Vallado 4th ed. §9.6): -3/2 n J2 (R/a)^2 cos i equals the
  // nodal rate the core takes for the Sun's, 1.990968719e-7 rad/s; WGS-84 a = 6378137 m,
  // mu = 3.986004418e14 m^3/s^2, J2 = 1.08262668e-3 (doc/formats.md §1.6).
  const double a_m = 6378137.0 + 650e3;
  const double n_rad_s = std::sqrt(3.986004418e14 / (a_m * a_m * a_m));
  const double sun_rate_rad_s = 1.990968719e-7;
  const double i_expected_rad =
      std::acos(-sun_rate_rad_s / (1.5 * n_rad_s * 1.08262668e-3 * std::pow(6378137.0 / a_m, 2)));
  const Eigen::Vector3d h = s.r_m.cross(s.v_m_s);
  const double i_rad = std::acos(h.z() / h.norm());

  const Eigen::Vector3d r_equator_m = Ellipsoid::fromKind(EllipsoidKind::Krasovsky).toEcef_m({});
  bool ok = check(std::abs(s.r_m.norm() - a_m) < 1e-3, "radius is not R + 650 km");
  ok &= check(std::abs(i_rad - i_expected_rad) < 1e-9, "not the sun-synchronous inclination");
  ok &= check(std::abs(r_equator_m.x() - 6378245.0) < 1e-6, "Krasovsky a is not 6378245 m");
  std::printf("vizir consumer: |r| = %.3f m, i = %.9f deg (expected %.9f), Krasovsky a = %.3f m\n",
              s.r_m.norm(), i_rad * 180.0 / 3.14159265358979323846, i_expected_rad * 180.0 / 3.14159265358979323846, r_equator_m.x());
  return ok ? 0 : 1;
}
