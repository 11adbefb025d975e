// The validator's "no sun-synchronous orbit at this altitude" is the initial state's own
// condition (one function, sunSynchronousCosInclination): on either side of the highest
// altitude, for each ellipsoid, both agree.
#include <gtest/gtest.h>

#include "core/mission/mission_json.hpp"
#include "core/orbit/initial_state.hpp"
#include "tests/core/mission/mission_test_util.hpp"

namespace vizir {
namespace {

TEST(SunSynchronousRule, ValidatorAndInitialStateAgreeAtTheLimit) {
  Mission m = parseMission(test::baseScenario().dump(), "m.json");
  m.orbit.kind = OrbitKind::SunSynchronous;
  m.orbit.ltan_h = 10.5;
  const MissionClock clock(*utcToJulianDate(*parseUtcIso8601(m.epoch_utc)));
  for (EllipsoidKind e : {EllipsoidKind::Wgs84, EllipsoidKind::Krasovsky}) {
    m.ellipsoid = e;
    // The highest altitude: cos i = -1 there (cos i falls as the orbit grows).
    double lo = 150.0, hi = 40000.0;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (sunSynchronousCosInclination(equatorialRadius_m(e) + mid * 1e3) >= -1.0 ? lo : hi) = mid;
    }
    EXPECT_GT(lo, 5000.0);  // about 5970 km: J2 is strong enough below
    EXPECT_LT(lo, 7000.0);
    auto refusedHere = [&](double altitude_km) {
      m.orbit.altitude_km = altitude_km;
      for (const Diagnostic& d : validateMissionDiagnostics(m, "m.json"))
        if (d.pointer == "/orbit/altitude_km") return true;
      return false;
    };
    m.orbit.altitude_km = lo - 1.0;
    EXPECT_FALSE(refusedHere(lo - 1.0));
    EXPECT_NO_THROW(initialStateEci(m.orbit, clock, e));
    EXPECT_TRUE(refusedHere(lo + 1.0));
    EXPECT_THROW(initialStateEci(m.orbit, clock, e), NoSolutionError);
  }
}

TEST(SunSynchronousRule, CosInclinationIsTheJ2Condition) {
  // Independent: cos i = -Omega_dot_sun / (3/2 n J2 (R/a)^2), the constants written out.
  const double a = 6378137.0 + 600e3;
  const double n = std::sqrt(3.986004418e14 / (a * a * a));
  const double expected = -1.990968719e-7 / (1.5 * n * 1.08262668e-3 * std::pow(6378137.0 / a, 2));
  EXPECT_NEAR(sunSynchronousCosInclination(a), expected, 1e-14);
}

}  // namespace
}  // namespace vizir
