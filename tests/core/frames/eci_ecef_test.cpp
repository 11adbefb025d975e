#include "core/frames/eci_ecef.hpp"

#include <gtest/gtest.h>

#include "core/earth/constants.hpp"
#include "core/orbit/kepler_ephemeris.hpp"
#include "core/orbit/keplerian_elements.hpp"

namespace vizir {
namespace {

// Five-point central difference, error h^4 f^(5) / 30 (Abramowitz & Stegun 25.3.6).
template <class F>
Eigen::Vector3d derivative(F f, double t, double h) {
  return (-f(t + 2 * h) + 8.0 * f(t + h) - 8.0 * f(t - h) + f(t - 2 * h)) / (12.0 * h);
}

struct Fixture : ::testing::Test {
  Fixture() : er(*utcToJulianDate(*parseUtcIso8601("2026-03-20T10:00:00Z"))) { er.prepare(0, 7200); }
  EarthRotation er;
  KeplerEphemeris orbit{stateFromElements({7000e3, 0.01, 1.2, 0.5, 0.3, 0.1}, kEarthMu_m3_s2), 0.0,
                        kEarthMu_m3_s2};
};

TEST_F(Fixture, RoundTripPositionVelocityAcceleration) {
  for (double t = 0; t < 7000; t += 777) {
    const StateEci s = orbit.stateAt(t);
    const StateEci back = ecefToEci(eciToEcef(s, er, t), er, t);
    EXPECT_LT((back.r_m - s.r_m).norm(), 1e-8);
    EXPECT_LT((back.v_m_s - s.v_m_s).norm(), 1e-11);
    EXPECT_LT((back.a_m_s2 - s.a_m_s2).norm(), 1e-14);
  }
}

TEST_F(Fixture, VelocityIsTheDerivativeOfTheEcefPosition) {
  // v_ecef vs central difference of R(t) r_eci(t). The transport uses the nominal w, not the
  // true dR/dt: the difference is ~ |r| * (7.2921158553e-5 - rate of R) + precession ~ 1e-4 m/s.
  auto r_ecef = [&](double t) { return Eigen::Vector3d(er.R_ecef_from_eci(t) * orbit.stateAt(t).r_m); };
  double worst = 0;
  for (double t = 100; t < 7000; t += 913) {
    const StateEcef s = eciToEcef(orbit.stateAt(t), er, t);
    const double err = (derivative(r_ecef, t, 1.0) - s.v_m_s).norm();
    worst = std::max(worst, err);
    EXPECT_LT(err, 2e-4) << t;
    EXPECT_GT(err, 1e-6) << t;  // the nominal-w approximation is visible, as documented
  }
  std::printf("v_ecef transport vs d/dt(R r): worst %.3g m/s\n", worst);
}

TEST_F(Fixture, AccelerationIsTheDerivativeOfTheEcefVelocity) {
  // Here differentiate the transported velocity with a frozen-rate frame R(t) = Rz(-w t) R(t0)
  // exactly, so the Coriolis and centripetal terms are checked to rounding.
  const Eigen::Matrix3d R0 = er.R_ecef_from_eci(0.0);
  auto R = [&](double t) {
    const double c = std::cos(kEarthRate_rad_s * t), s = std::sin(kEarthRate_rad_s * t);
    Eigen::Matrix3d rz;
    rz << c, s, 0, -s, c, 0, 0, 0, 1;  // R3(w t): the frame turns by +w t about Z
    return Eigen::Matrix3d(rz * R0);
  };
  auto r = [&](double t) { return eciToEcef(orbit.stateAt(t), R(t)).r_m; };
  auto v = [&](double t) { return eciToEcef(orbit.stateAt(t), R(t)).v_m_s; };
  for (double t = 100; t < 7000; t += 913) {
    const StateEcef s = eciToEcef(orbit.stateAt(t), R(t));
    EXPECT_LT((derivative(r, t, 1.0) - s.v_m_s).norm(), 1e-8) << t;
    EXPECT_LT((derivative(v, t, 1.0) - s.a_m_s2).norm(), 1e-10) << t;
  }
}

TEST_F(Fixture, GroundPointAtRestHasZeroEcefVelocity) {
  const Eigen::Vector3d r_ecef(6378137.0, 0, 0);
  const Eigen::Matrix3d R = er.R_ecef_from_eci(10.0);
  StateEcef g;
  g.r_m = r_ecef;
  const StateEci gi = ecefToEci(g, R);
  EXPECT_NEAR(gi.v_m_s.norm(), kEarthRate_rad_s * 6378137.0, 1e-9);
  EXPECT_NEAR(gi.a_m_s2.norm(), kEarthRate_rad_s * kEarthRate_rad_s * 6378137.0, 1e-12);
  EXPECT_LT(eciToEcef(gi, R).v_m_s.norm(), 1e-9);
}

}  // namespace
}  // namespace vizir
