#include <gtest/gtest.h>

#include "core/earth/constants.hpp"
#include "core/earth/sun.hpp"
#include "core/frames/earth_rotation.hpp"
#include "core/orbit/initial_state.hpp"
#include "core/orbit/kepler_ephemeris.hpp"
#include "core/orbit/keplerian_elements.hpp"
#include "core/orbit/make_ephemeris.hpp"
#include "core/orbit/numerical_ephemeris.hpp"
#include "core/orbit/tabulated_ephemeris.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

MissionClock clock2026() { return MissionClock(*utcToJulianDate(*parseUtcIso8601("2026-03-20T10:00:00Z"))); }
const GravityJ2 kTwoBody{kEarthMu_m3_s2, 0.0, kEarthJ2Radius_m};
const GravityJ2 kWithJ2{kEarthMu_m3_s2, kEarthJ2, kEarthJ2Radius_m};

double energy(const StateEci& s) { return s.v_m_s.squaredNorm() / 2 - kEarthMu_m3_s2 / s.r_m.norm(); }

TEST(InitialState, CircularRadiusAndSpeed) {
  OrbitSpec o;
  o.kind = OrbitKind::Circular;
  o.altitude_km = 600;
  o.inclination_deg = 97.8;
  o.raan_deg = 131;
  o.arg_latitude_deg = 30;
  const StateEci s = initialStateEci(o, clock2026());
  EXPECT_NEAR(s.r_m.norm(), 6378137.0 + 600e3, 1e-6);
  EXPECT_NEAR(s.v_m_s.norm(), std::sqrt(kEarthMu_m3_s2 / (6378137.0 + 600e3)), 1e-9);
  EXPECT_NEAR(s.r_m.dot(s.v_m_s), 0.0, 1e-3);
  const KeplerianElements el = elementsFromState(s, kEarthMu_m3_s2);
  EXPECT_NEAR(el.i_rad * kRadToDeg, 97.8, 1e-10);
  EXPECT_NEAR(el.raan_rad * kRadToDeg, 131.0, 1e-10);
  EXPECT_NEAR(argumentOfLatitude_rad(s) * kRadToDeg, 30.0, 1e-10);
  EXPECT_NEAR(initialStateEci(o, clock2026(), EllipsoidKind::Krasovsky).r_m.norm(), 6378245.0 + 600e3, 1e-6);
}

TEST(InitialState, KeplerianRoundTrip) {
  OrbitSpec o;
  o.kind = OrbitKind::Keplerian;
  o.a_km = 6903.137;  // 002 §5.2 example: Hp = 350 km, Ha = 700 km over 6378.137 km
  o.e = 175.0 / 6903.137;
  o.inclination_deg = 60;
  o.raan_deg = 20;
  o.arg_perigee_deg = 40;
  o.true_anomaly_deg = 90;
  const KeplerianElements el = elementsFromState(initialStateEci(o, clock2026()), kEarthMu_m3_s2);
  EXPECT_NEAR(el.a_m, 6903137.0, 1e-5);
  EXPECT_NEAR(el.e, o.e, 1e-12);
  EXPECT_NEAR(el.arg_perigee_rad * kRadToDeg, 40, 1e-9);
  EXPECT_NEAR(el.true_anomaly_rad * kRadToDeg, 90, 1e-9);
}

TEST(InitialState, SunSynchronousInclinationAt600km) {
  EXPECT_NEAR(sunSynchronousInclination_rad(6378137.0 + 600e3) * kRadToDeg, 97.79, 0.01);
  EXPECT_NEAR(j2NodalRate_rad_s(6978137.0, 0, sunSynchronousInclination_rad(6978137.0)),
              kSunSynchronousNodeRate_rad_s, 1e-18);
  EXPECT_THROW(sunSynchronousInclination_rad(20000e3), NoSolutionError);
}

TEST(InitialState, SunSynchronousRaanFollowsLtan) {
  const MissionClock c = clock2026();
  for (double ltan : {6.0, 10.5, 13.75, 22.0}) {
    OrbitSpec o;
    o.kind = OrbitKind::SunSynchronous;
    o.altitude_km = 600;
    o.ltan_h = ltan;
    const KeplerianElements el = elementsFromState(initialStateEci(o, c), kEarthMu_m3_s2);
    double d = (sunRightAscension_rad(c.tt(0)) - el.raan_rad) * kRadToDeg - (12.0 - ltan) * 15.0;
    d = std::remainder(d, 360.0);
    EXPECT_NEAR(d, 0.0, 1e-9) << ltan;
    EXPECT_NEAR(el.i_rad * kRadToDeg, 97.787, 0.01);
  }
  // Rough independent check of the Sun's GCRF RA: equinox 2026-03-20 ~14:46 UTC, 4.8 h later
  // (-0.21 deg in RA at 0.986 deg/day / cos(eps)), and the equinox of date lies ~0.336 deg
  // (26.2 yr x 46.1"/yr general precession in RA) east of the GCRF origin: about -0.54 deg.
  EXPECT_NEAR(std::remainder(sunRightAscension_rad(c.tt(0)) * kRadToDeg, 360.0), -0.54, 0.05);
}

TEST(KeplerEphemeris, CircularAndEllipticPeriodsAndInvariants) {
  for (double e : {0.0, 1e-9, 0.1, 0.7}) {
    const StateEci s0 = stateFromElements({7000e3, e, 1.0, 0.3, 0.5, 0.2}, kEarthMu_m3_s2);
    const KeplerEphemeris k(s0, 0.0, kEarthMu_m3_s2);
    const double period = 2 * kPi * std::sqrt(std::pow(7000e3, 3) / kEarthMu_m3_s2);
    EXPECT_LT((k.stateAt(period).r_m - s0.r_m).norm(), 1e-5) << e;
    EXPECT_LT((k.stateAt(-3 * period).v_m_s - s0.v_m_s).norm(), 1e-8) << e;
    const StateEci s = k.stateAt(1234.5);
    EXPECT_NEAR(energy(s) / energy(s0), 1.0, 1e-13);
    EXPECT_LT((s.r_m.cross(s.v_m_s) - s0.r_m.cross(s0.v_m_s)).norm() / s0.r_m.cross(s0.v_m_s).norm(), 1e-13);
  }
}

TEST(NumericalEphemeris, TwoBodyMatchesKeplerOverADay) {
  for (double e : {0.0, 0.1}) {
    const StateEci s0 = stateFromElements({6978137.0, e, 1.7, 0.3, 0.5, 0.2}, kEarthMu_m3_s2);
    const NumericalEphemeris num(s0, kTwoBody, 0.0, 86400.0);
    const KeplerEphemeris kep(s0, 0.0, kEarthMu_m3_s2);
    double worst_r = 0, worst_e = 0, worst_h = 0;
    const double h0 = s0.r_m.cross(s0.v_m_s).norm();
    for (double t = 0; t <= 86400; t += 97.3) {
      const StateEci a = num.stateAt(t), b = kep.stateAt(t);
      worst_r = std::max(worst_r, (a.r_m - b.r_m).norm());
      worst_e = std::max(worst_e, std::abs(energy(a) / energy(s0) - 1));
      worst_h = std::max(worst_h, std::abs(a.r_m.cross(a.v_m_s).norm() / h0 - 1));
      EXPECT_LT((a.a_m_s2 - b.a_m_s2).norm(), 1e-9);
    }
    std::printf("RK4 two-body e=%.1f vs Kepler, 1 day: |dr| %.3g m, energy %.3g, |h| %.3g\n", e,
                worst_r, worst_e, worst_h);
    EXPECT_LT(worst_r, 5e-3);
    EXPECT_LT(worst_e, 1e-10);
    EXPECT_LT(worst_h, 1e-10);
    // backward span too
    const NumericalEphemeris back(s0, kTwoBody, -6000.0, 0.0);
    EXPECT_LT((back.stateAt(-5999.0).r_m - kep.stateAt(-5999.0).r_m).norm(), 1e-3);
  }
}

TEST(NumericalEphemeris, DenseOutputMatchesIntegratorSteps) {
  const StateEci s0 = stateFromElements({6978137.0, 0.01, 1.7, 0.3, 0.5, 0.2}, kEarthMu_m3_s2);
  NumericalEphemerisOptions every_step;
  every_step.node_stride = 1;  // nodes = every RK4 step: the integrator's own states
  const NumericalEphemeris fine(s0, kWithJ2, 0, 20000, every_step);
  const NumericalEphemeris coarse(s0, kWithJ2, 0, 20000);  // nodes every 10 steps
  double wr = 0, wv = 0, wa = 0;
  for (double t = 1; t < 20000; t += 7) {
    const StateEci a = fine.stateAt(t), b = coarse.stateAt(t);
    wr = std::max(wr, (a.r_m - b.r_m).norm());
    wv = std::max(wv, (a.v_m_s - b.v_m_s).norm());
    wa = std::max(wa, (a.a_m_s2 - b.a_m_s2).norm());
  }
  std::printf("dense output vs integrator steps: |dr| %.3g m, |dv| %.3g m/s, |da| %.3g m/s2\n",
              wr, wv, wa);
  EXPECT_LT(wr, 1e-6);
  EXPECT_LT(wv, 1e-9);
  EXPECT_LT(wa, 1e-9);
  // a is consistent with dv/dt (derivative of the interpolant) and with the model at nodes.
  const double t = 5003.3, h = 0.01;
  EXPECT_LT(((coarse.stateAt(t + h).v_m_s - coarse.stateAt(t - h).v_m_s) / (2 * h) -
             coarse.stateAt(t).a_m_s2).norm(), 1e-8);
  EXPECT_LT((coarse.stateAt(t).a_m_s2 - kWithJ2.acceleration_m_s2(coarse.stateAt(t).r_m)).norm(), 1e-9);
  EXPECT_THROW(coarse.stateAt(20061.0), InputError);
  EXPECT_NO_THROW(coarse.stateAt(20059.0));
}

TEST(NumericalEphemeris, J2NodalRegressionMatchesSecularTheory) {
  for (double inc_deg : {51.6, 97.8, 30.0}) {
    const double a = 6978137.0, i = inc_deg * kDegToRad;
    const StateEci s0 = stateFromElements({a, 0.0, i, 1.0, 0.0, 0.0}, kEarthMu_m3_s2);
    const NumericalEphemeris num(s0, kWithJ2, 0, 86400);
    // Mean rate from the osculating node sampled once per revolution (removes short periods).
    const double period = 2 * kPi * std::sqrt(a * a * a / kEarthMu_m3_s2);
    const double t1 = 14 * period;
    const double d = std::remainder(raanAboutPole_rad(num.stateAt(t1), kWithJ2.pole) -
                                        raanAboutPole_rad(num.stateAt(0), kWithJ2.pole),
                                    2 * kPi);
    const double rate = d / t1, theory = j2NodalRate_rad_s(a, 0.0, i);
    std::printf("J2 nodal rate i=%.1f: %.6g vs theory %.6g rad/s (%.3f %%)\n", inc_deg, rate,
                theory, 100 * (rate / theory - 1));
    EXPECT_NEAR(rate / theory, 1.0, 0.01);
  }
}

TEST(MakeEphemeris, ChoosesModelAndPoleIsNearZ) {
  const MissionClock c = clock2026();
  OrbitSpec o;
  o.j2 = false;
  auto kep = makeEphemeris(o, c, 0, 1000);
  EXPECT_NE(dynamic_cast<const KeplerEphemeris*>(kep.get()), nullptr);
  o.j2 = true;
  auto num = makeEphemeris(o, c, 0, 1000);
  ASSERT_NE(dynamic_cast<const NumericalEphemeris*>(num.get()), nullptr);
  EXPECT_LT((num->stateAt(0).r_m - kep->stateAt(0).r_m).norm(), 1e-6);
  // CIP vs GCRF Z in 2026: precession ~20"/yr in declination: ~0.14 deg.
  const double tilt = std::acos(earthPoleEci(c.tt(0)).z()) * kRadToDeg;
  EXPECT_GT(tilt, 0.05);
  EXPECT_LT(tilt, 0.3);
}

TEST(TabulatedEphemeris, HermiteThroughSamples) {
  const StateEci s0 = stateFromElements({6978137.0, 0.001, 1.7, 0.3, 0.5, 0.2}, kEarthMu_m3_s2);
  const KeplerEphemeris k(s0, 0.0, kEarthMu_m3_s2);
  std::vector<EphemerisSample> cubic, quintic;
  for (double t = 0; t <= 600; t += 10) {
    cubic.push_back({t, k.stateAt(t), false});
    quintic.push_back({t, k.stateAt(t), true});
  }
  const TabulatedEphemeris tc(cubic), tq(quintic);
  EXPECT_FALSE(tc.quintic());
  EXPECT_TRUE(tq.quintic());
  double wc = 0, wq = 0;
  for (double t = 0.5; t < 600; t += 3.7) {
    wc = std::max(wc, (tc.stateAt(t).r_m - k.stateAt(t).r_m).norm());
    wq = std::max(wq, (tq.stateAt(t).r_m - k.stateAt(t).r_m).norm());
  }
  std::printf("tabulated 10 s: cubic |dr| %.3g m, quintic %.3g m\n", wc, wq);
  EXPECT_LT(wc, 1e-2);
  EXPECT_LT(wq, 1e-6);
  EXPECT_LT((tq.stateAt(600).r_m - k.stateAt(600).r_m).norm(), 1e-9);
  EXPECT_THROW(tq.stateAt(601), InputError);
  EXPECT_THROW(TabulatedEphemeris({cubic[1], cubic[0]}), InputError);
}

}  // namespace
}  // namespace vizir
