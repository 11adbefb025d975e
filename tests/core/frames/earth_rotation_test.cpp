#include "core/frames/earth_rotation.hpp"

#include <Eigen/Geometry>
#include <random>
#include <gtest/gtest.h>

#include <erfa.h>

#include "core/earth/constants.hpp"

namespace vizir {
namespace {

JulianDate2 epoch2026() { return *utcToJulianDate(*parseUtcIso8601("2026-03-20T10:00:00Z")); }

double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a * b.transpose()).angle();
}

TEST(EarthRotation, MatchesEraC2t06aAtRandomTimesOverADay) {
  EarthRotation er(epoch2026());
  er.prepare(0.0, 86400.0);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> t(0.0, 86400.0);
  double worst = 0.0, worst_elem = 0.0;
  for (int i = 0; i < 300; ++i) {
    const double ts = t(rng);
    const Eigen::Matrix3d fast = er.R_ecef_from_eci(ts), direct = er.R_ecef_from_eci_direct(ts);
    worst = std::max(worst, angleBetween(fast, direct));
    worst_elem = std::max(worst_elem, (fast - direct).cwiseAbs().maxCoeff());
  }
  RecordProperty("worst_angle_rad", std::to_string(worst));
  EXPECT_LT(worst, 1e-11);
  EXPECT_LT(worst_elem, 1e-11);
  std::printf("EarthRotation vs eraC2t06a: worst angle %.3g rad, worst element %.3g\n", worst,
              worst_elem);
}

TEST(EarthRotation, OutsidePreparedSpanAndNegativeTimesAlsoExact) {
  const EarthRotation er(epoch2026());  // nothing prepared: the lazy cache
  for (double ts : {-7200.5, -1.0, 0.0, 299.999, 1e5, 3.3e6}) {
    EXPECT_LT(angleBetween(er.R_ecef_from_eci(ts), er.R_ecef_from_eci_direct(ts)), 1e-11) << ts;
  }
}

TEST(EarthRotation, IsOrthonormalAndProper) {
  EarthRotation er(epoch2026());
  er.prepare(0, 3600);
  for (double ts = 0; ts <= 3600; ts += 123.4) {
    const Eigen::Matrix3d R = er.R_ecef_from_eci(ts);
    EXPECT_LT((R * R.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
  }
}

TEST(EarthRotation, TioLocatorIsIncluded) {
  // s' ~ -47 uas/century: ~1.2e-11 rad in 2026. Dropping it would show at the 1e-11 level;
  // check we track eraC2t06a to far better than that (so s' is in).
  // Compared with eraC2t06a on the same precise UT1 split (time_scales.hpp ut1Split) so that
  // the comparison is not limited by the 1.6e-7 s rounding of "days since J2000 + t".
  const EarthRotation er(epoch2026());
  const MissionClock& clock = er.clock();
  const JulianDate2 tt = clock.tt(1000.0), ut1 = clock.ut1Split(1000.0);
  double rc2t[3][3];
  eraC2t06a(tt.jd1, tt.jd2, ut1.jd1, ut1.jd2, 0.0, 0.0, rc2t);
  Eigen::Matrix3d direct;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) direct(i, j) = rc2t[i][j];
  EXPECT_LT(angleBetween(er.R_ecef_from_eci(1000.0), direct), 2e-12);
  // Against the contract's split itself: equal to that split's own rounding (~1e-11 rad).
  EXPECT_LT(angleBetween(er.R_ecef_from_eci(1000.0), er.R_ecef_from_eci_direct(1000.0)), 2e-11);
}

TEST(EarthRotation, RotationRateConsistentWithNominalOmega) {
  // ERA advances at 2 pi * 1.00273781191135448 / 86400 = 7.292115146706979e-5 rad/s (UT1).
  // The CIO is non-rotating, so R turns about Z at the ERA rate (measured 7.2921151476e-5).
  // doc/formats.md §1.3's nominal 7.2921158553e-5 rad/s (the IERS value, relative to the precessing
  // equinox) is 9.7e-8 higher: consistent to 1e-7 relative, as the brief asks, no better.
  EarthRotation er(epoch2026());
  er.prepare(0, 86400);
  const double dt = 600.0;
  const Eigen::Matrix3d dR = er.R_ecef_from_eci(dt) * er.R_ecef_from_eci(0.0).transpose();
  const Eigen::AngleAxisd aa(dR);
  EXPECT_GT(std::abs(aa.axis().z()), 1.0 - 1e-9);
  const double rate = aa.angle() / dt;
  std::printf("rate of R about Z %.15g rad/s, ERA rate %.15g\n", rate,
              (er.earthRotationAngle_rad(dt) - er.earthRotationAngle_rad(0.0)) / dt);
  EXPECT_NEAR(rate / kEarthRate_rad_s, 1.0, 1e-7);
  const double era_rate =
      (er.earthRotationAngle_rad(dt) - er.earthRotationAngle_rad(0.0)) / dt;
  // jd2 rounding (~1.6e-7 s per value in 2026) limits this difference quotient to ~3e-14.
  EXPECT_NEAR(era_rate, 7.292115146706979e-5, 5e-14);
  EXPECT_NEAR(era_rate / kEarthRate_rad_s, 1.0, 1e-7);
}

}  // namespace
}  // namespace vizir

#include <thread>

namespace vizir {
namespace {

TEST(EarthRotation, LazyCacheIsThreadSafe) {
  const EarthRotation er(epoch2026());  // unprepared: every thread fills the lazy cache
  std::vector<std::thread> threads;
  std::vector<double> worst(4, 0.0);
  for (int k = 0; k < 4; ++k)
    threads.emplace_back([&, k] {
      for (int i = 0; i < 200; ++i) {
        const double t = 37.0 * i + 5.0 * k;
        worst[k] = std::max(worst[k], angleBetween(er.R_ecef_from_eci(t), er.R_ecef_from_eci_direct(t)));
      }
    });
  for (auto& th : threads) th.join();
  for (double w : worst) EXPECT_LT(w, 1e-11);
}

}  // namespace
}  // namespace vizir
