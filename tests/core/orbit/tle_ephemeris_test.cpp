// The TLE orbit as the mission sees it: SGP4's time origin mapped onto the mission epoch, TEME
// turned into GCRF (the rotation itself is checked against Vallado et al. 2006's example in
// tests/core/frames), velocity and acceleration consistent with the positions, SGP4's errors
// reported with their time.
#include <gtest/gtest.h>

#include "core/frames/celestial_frames.hpp"
#include "core/orbit/tle_ephemeris.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

// Verification case 00005 (SGP4-VER.TLE), epoch 2000-06-27 18:50:19.733568 UTC (day 179.78495062).
const char* kL1 = "1 00005U 58002B   00179.78495062  .00000023  00000-0  28098-4 0  4753";
const char* kL2 = "2 00005  34.2682 348.7242 1859667 331.7664  19.3264 10.82419157413667";

MissionClock clockAt(const Tle& t, double offset_s) {
  return MissionClock(addSeconds(tleEpochUtc(t), offset_s));
}

TEST(TleEphemeris, MissionTimeIsTsince) {
  const Tle tle = parseTle(kL1, kL2);
  // Mission epoch 360 min after the TLE's: t = 0 is tsince 360 (tcppver.out's second line).
  const TleEphemeris eph(tle, clockAt(tle, 21600.0), -600.0, 3600.0);
  EXPECT_NEAR(eph.tsince_min(0.0), 360.0, 1e-7);
  const StateEci teme = eph.stateTeme(0.0);
  EXPECT_NEAR(teme.r_m.x(), -7154031.20202, 2e-3);
  EXPECT_NEAR(teme.r_m.y(), -3783176.82504, 2e-3);
  EXPECT_NEAR(teme.r_m.z(), -3536194.12294, 2e-3);
  EXPECT_NEAR(teme.v_m_s.x(), 4741.887409, 2e-6 * 1e3);
}

TEST(TleEphemeris, GcrfIsTemeTurnedByErfa) {
  // The sample mission's Sentinel-2A-like TLE (LEO, e = 1e-4), epoch 2026-08-28.
  const Tle tle = parseTle("1 40697U 15028A   26240.35000000  .00000072  00000+0  43619-4 0  9999",
                           "2 40697  98.5680 315.2247 0001012  94.1420 265.9880 14.30818200577455");
  const MissionClock clock = clockAt(tle, 2160.0);
  const TleEphemeris eph(tle, clock, 0.0, 7200.0);
  for (double t : {0.0, 1234.5, 7000.0, 50000.0 /* beyond the table */}) {
    const StateEci g = eph.stateAt(t), teme = eph.stateTeme(t);
    const Eigen::Matrix3d R = R_frame_from_gcrf(CelestialFrame::Teme, clock, t);
    EXPECT_LT((g.r_m - R.transpose() * teme.r_m).norm(), 1e-6) << t;
    EXPECT_GT((g.r_m - teme.r_m).norm(), 1e4) << "TEME is not GCRF (26 years of precession)";
    // SGP4's velocity is its own formula, not the exact derivative of its position: they agree
    // to 2 cm/s in LEO (1 m/s for the verification set's e = 0.19 case 00005). The acceleration
    // is the derivative of that velocity.
    const double h = 1.0;
    const StateEci a = eph.stateAt(t - h), b = eph.stateAt(t + h);
    EXPECT_LT(((b.r_m - a.r_m) / (2 * h) - g.v_m_s).norm(), 0.03) << t;
    EXPECT_LT(((b.v_m_s - a.v_m_s) / (2 * h) - g.a_m_s2).norm(), 1e-5) << t;
    // and gravity dominates the acceleration: within 0.2 % of mu / r^2 (J2 and the rest)
    EXPECT_NEAR(g.a_m_s2.norm() * g.r_m.squaredNorm() / 3.986008e14, 1.0, 2e-3) << t;
  }
}

TEST(TleEphemeris, DecayIsReportedWithItsTime) {
  // Verification case 28872 (MINOTAUR R/B, perigee -51 km): SGP4 stops at 55 min.
  const Tle tle = parseTle("1 28872U 05037B   05333.02012661  .25992681  00000-0  24476-3 0  1534",
                           "2 28872  96.4736 157.9986 0303955 244.0492 110.6523 16.46015938 10708");
  const TleEphemeris eph(tle, clockAt(tle, 0.0), 0.0, 3600.0);
  EXPECT_NO_THROW(eph.stateAt(50 * 60.0));
  try {
    eph.stateAt(55 * 60.0);
    ADD_FAILURE() << "no error";
  } catch (const NoSolutionError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("TLE 28872"), std::string::npos) << m;
    EXPECT_NE(m.find("t = 3300.000 s"), std::string::npos) << m;
    EXPECT_NE(m.find("decayed"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace vizir
