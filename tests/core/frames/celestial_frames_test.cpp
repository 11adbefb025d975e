// CCSDS frames against checks that do not go through the code under test: the IERS 2010 frame
// bias constants, the CIP of eraXy06's own series, GTOD = ITRF without polar motion, the TEME
// example of Vallado et al. (2006), orthonormality and the fast path against the direct one.
#include <gtest/gtest.h>

#include <erfa.h>

#include <Eigen/Geometry>

#include "core/frames/celestial_frames.hpp"
#include "core/telemetry/telemetry_time.hpp"

namespace vizir {
namespace {

constexpr double kMas = 1e-3 / 206264.80624709636;

double angleOf(const Eigen::Matrix3d& R) { return Eigen::AngleAxisd(R).angle(); }

/// Passive (frame) rotation about axis k by a: v' = R v.
Eigen::Matrix3d Rk(int k, double a) { return Eigen::AngleAxisd(-a, Eigen::Vector3d::Unit(k)).toRotationMatrix(); }

JulianDate2 tt2026() { return JulianDate2{2451545.0, 9574.5}; }

TEST(CelestialFrames, Eme2000IsGcrfTurnedByTheIers2010FrameBias) {
  // IERS Conventions 2010 §5.5.4 eq 5.22: B = R1(-eta0) R2(xi0) R3(dalpha0), xi0 = -16.617 mas,
  // eta0 = -6.819 mas, dalpha0 = -14.6 mas.
  const Eigen::Matrix3d B = Rk(0, 6.8192 * kMas) * Rk(1, -16.6170 * kMas) * Rk(2, -14.6 * kMas);
  const Eigen::Matrix3d R = R_frame_from_gcrf(CelestialFrame::Eme2000, tt2026(), tt2026());
  EXPECT_LT(angleOf(R * B.transpose()), 0.01 * kMas);
  EXPECT_NEAR(angleOf(R), 23.15 * kMas, 0.05 * kMas);
  // At 7000 km across the bias axis: 0.79 m (the figure of doc/formats.md §5.4).
  const Eigen::Vector3d axis = Eigen::AngleAxisd(R).axis();
  const Eigen::Vector3d r = 7e6 * axis.unitOrthogonal();
  EXPECT_NEAR((R * r - r).norm(), 0.786, 0.005);
  // Constant: the same at any date.
  EXPECT_LT(angleOf(R * R_frame_from_gcrf(CelestialFrame::Eme2000, JulianDate2{2451545.0, 0.0}, {}).transpose()), 1e-15);
}

TEST(CelestialFrames, TodPoleIsTheCipOfTheSeries) {
  // eraXy06 evaluates the CIP's X, Y from their own series (not from the NPB matrix).
  const JulianDate2 tt = tt2026();
  double x = 0, y = 0;
  eraXy06(tt.jd1, tt.jd2, &x, &y);
  const Eigen::Matrix3d R = R_frame_from_gcrf(CelestialFrame::Tod, tt, tt);
  const Eigen::Vector3d pole = R.row(2).transpose();
  EXPECT_LT((pole - Eigen::Vector3d(x, y, std::sqrt(1 - x * x - y * y))).norm(), 1e-3 * kMas * 1000);
  // 26 years of precession (~20 arcsec a year of the pole): ~0.14 deg between the TOD and GCRF poles.
  EXPECT_NEAR(std::acos(pole.z()) * 180 / M_PI, 0.14, 0.03);
  // MOD and TOD differ by the nutation (under 20 arcsec).
  const Eigen::Matrix3d M = R_frame_from_gcrf(CelestialFrame::Mod, tt, tt);
  EXPECT_LT(angleOf(R * M.transpose()), 20e3 * kMas);
  EXPECT_GT(angleOf(R * M.transpose()), 1e3 * kMas);
}

TEST(CelestialFrames, TemeOfValladoEtAl2006) {
  // Vallado, Crawford, Hujsak, Kelso, "Revisiting Spacetrack Report #3", AIAA 2006-6753, the
  // TEME -> GCRF example: 2004-04-06T07:51:28.386009 UTC (TAI - UTC = 32 s),
  // r_TEME = (5094.18016210, 6127.64465950, 6380.34453270) km ->
  // r_GCRF = (5102.508958, 6123.011401, 6378.136928) km (IAU-76/FK5 with the day's EOP nutation
  // corrections; IAU 2006/2000A needs none: they agree to the centimetre).
  const auto utc = parseEpochExact("2004-04-06T07:51:28.386009", TimeSystem::Utc);
  ASSERT_TRUE(utc);
  JulianDate2 tt = julianTai(*utc);
  tt.jd2 += 32.184 / 86400.0;
  const Eigen::Vector3d r_teme(5094.18016210, 6127.64465950, 6380.34453270);
  const Eigen::Vector3d r_gcrf = R_frame_from_gcrf(CelestialFrame::Teme, tt, tt).transpose() * r_teme;
  EXPECT_LT((r_gcrf - Eigen::Vector3d(5102.508958, 6123.011401, 6378.136928)).norm() * 1e3, 0.12);  // measured 0.109 m
  // TEME is TOD turned about the common Z by the equation of the equinoxes (~1 arcsec here).
  const Eigen::Matrix3d d = R_frame_from_gcrf(CelestialFrame::Teme, tt, tt) *
                            R_frame_from_gcrf(CelestialFrame::Tod, tt, tt).transpose();
  EXPECT_NEAR(Eigen::AngleAxisd(d).angle(), std::abs(eraEe06a(tt.jd1, tt.jd2)), 1e-15);
}

TEST(CelestialFrames, GtodIsItrfWithoutPolarMotion) {
  const JulianDate2 tt = tt2026();
  const JulianDate2 ut1{tt.jd1, tt.jd2 - 69.184 / 86400.0};
  const Eigen::Matrix3d g = R_frame_from_gcrf(CelestialFrame::Gtod, tt, ut1);
  const Eigen::Matrix3d i = R_frame_from_gcrf(CelestialFrame::Itrf, tt, ut1);
  EXPECT_LT(angleOf(g * i.transpose()), 0.02 * kMas);  // the TIO locator s' only (-47 uas a century: 12 uas)
}

TEST(CelestialFrames, FastPathFollowsTheDirectMatricesAndAllAreRotations) {
  const JulianDate2 epoch{2451545.0, 9574.25};
  const MissionClock clock(epoch);
  for (CelestialFrame f : {CelestialFrame::Eme2000, CelestialFrame::Mod, CelestialFrame::Tod, CelestialFrame::Teme,
                           CelestialFrame::Gtod, CelestialFrame::Itrf}) {
    FrameOfDate fast(f, epoch);
    for (double t : {0.0, 17.5, 299.9, 1234.5, 86399.0}) {
      const Eigen::Matrix3d direct = R_frame_from_gcrf(f, clock, t);
      EXPECT_LT((direct * direct.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
      // Within 2e-11 rad (0.004 mas, 0.1 mm at 7000 km): the direct path's two-part JD keeps only
      // ~1.6e-7 s (1e-11 rad of Earth rotation); linear nutation between 600 s nodes, ~1e-12 rad.
      EXPECT_LT(angleOf(fast.R_frame_from_gcrf(t) * direct.transpose()), 2e-11) << static_cast<int>(f) << " " << t;
    }
  }
}

}  // namespace
}  // namespace vizir
