// The Moon of ERFA eraMoon98 against Meeus, Astronomical Algorithms (2nd ed.) example 47.a:
// 1992 April 12, 0h TD: apparent alpha = 134.688470 deg, delta = 13.768368 deg (true equator
// of date), distance 368409.7 km. Our position is geometric in GCRS: rotated to the true equator
// of date by eraPnm06a; the remaining differences are Moon98's accuracy (~10") and the annual
// aberration Meeus includes (~20").
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <erfa.h>

#include <cmath>
#include <cstdio>

#include "core/earth/constants.hpp"
#include "core/earth/moon.hpp"

namespace vizir {
namespace {

TEST(Moon, MatchesMeeusExample47a) {
  const JulianDate2 tt{2448724.5, 0.0};
  const Eigen::Vector3d r = moonPositionEci_m(tt);
  double npb[3][3];
  eraPnm06a(tt.jd1, tt.jd2, npb);
  Eigen::Matrix3d R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = npb[i][j];
  const Eigen::Vector3d u = (R * r).normalized();
  double ra = std::atan2(u.y(), u.x()) / kDegToRad;
  if (ra < 0) ra += 360.0;
  const double dec = std::asin(u.z()) / kDegToRad;
  const double d_ra_arcsec = (ra - 134.688470) * 3600.0 * std::cos(dec * kDegToRad);
  const double d_dec_arcsec = (dec - 13.768368) * 3600.0;
  std::printf("Moon98 vs Meeus 47.a: dRA cos(dec) %.1f\", dDec %.1f\", dDistance %.1f km\n", d_ra_arcsec,
              d_dec_arcsec, r.norm() / 1e3 - 368409.7);
  EXPECT_LT(std::hypot(d_ra_arcsec, d_dec_arcsec), 60.0);
  EXPECT_NEAR(r.norm() / 1e3, 368409.7, 30.0);
}

TEST(Moon, DirectionFromASpacecraftShowsTheParallax) {
  const JulianDate2 tt{2460000.5, 0.3};
  const Eigen::Vector3d moon = moonPositionEci_m(tt);
  // 7000 km from the centre, perpendicular to the Moon: parallax atan(7000 / |moon|) ~ 1 deg.
  const Eigen::Vector3d r = moon.unitOrthogonal() * 7.0e6;
  const double parallax = std::acos(moonDirectionFrom(r, tt).dot(moon.normalized()));
  EXPECT_NEAR(parallax, std::atan(7.0e6 / moon.norm()), 1e-12);
  EXPECT_GT(parallax, 0.9 * kDegToRad);
}

}  // namespace
}  // namespace vizir
