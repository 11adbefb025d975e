#include <gtest/gtest.h>

#include <cmath>

#include "core/route/seed000_curve.hpp"

namespace vizir {
namespace {

TEST(Seed000Curve, FollowsEquation13OnTheEllipsoid) {
  const Ellipsoid e = Ellipsoid::krasovsky();
  const Seed000Curve c(e, {});
  for (double p : {1.2e-3, 1.6e-3, 2.0e-3}) {
    const Eigen::Vector3d r = c.pointAtParameter(p);
    const double phi = M_PI / 2 - 100.0 * p;
    EXPECT_NEAR(std::asin(r.z() / r.norm()), phi, 1e-12);  // geocentric latitude
    EXPECT_NEAR(std::atan2(r.y(), r.x()), 0.05 * std::sin(1000.0 * p) / std::sin(100.0 * p), 1e-12);
    EXPECT_NEAR(e.toGeodetic(r).h_m, 0.0, 1e-6);  // on the surface
  }
}

TEST(Seed000Curve, AnalyticDerivativeMatchesCentralDifference) {
  const Seed000Curve c(Ellipsoid::krasovsky(), {0.05, 3000.0, 100.0, 1.2e-3, 2.0e-3});
  for (double p : {1.25e-3, 1.5e-3, 1.9e-3}) {
    const double h = 1e-9;
    const Eigen::Vector3d fd = (c.pointAtParameter(p + h) - c.pointAtParameter(p - h)) / (2 * h);
    EXPECT_LT((fd - c.derivativeAtParameter(p)).norm() / fd.norm(), 1e-7);
  }
}

TEST(Seed000Curve, IsParameterisedByArcLength) {
  const Seed000Curve c(Ellipsoid::krasovsky(), {});
  // The window is ~510 km along the meridian and swings little: length a bit more than that.
  EXPECT_GT(c.length_m(), 505e3);
  EXPECT_LT(c.length_m(), 545e3);
  for (double s : {0.0, 1e3, 123456.0, 400e3}) {
    const double ds = 10.0;
    const double chord = (c.point_ecef_m(s + ds) - c.point_ecef_m(s)).norm();
    EXPECT_NEAR(chord, ds, 1e-6);
    EXPECT_NEAR(c.tangent_ecef(s).norm(), 1.0, 1e-12);
    const Eigen::Vector3d fd = (c.point_ecef_m(s + 0.5) - c.point_ecef_m(s - 0.5));
    if (s > 1.0) {
      EXPECT_LT((fd - c.tangent_ecef(s)).norm(), 1e-7);
    }
  }
  EXPECT_NEAR(c.parameterAt(c.length_m()), 2.0e-3, 1e-15);
}

TEST(Seed000Curve, RejectsAWindowThroughThePoleOrBeyondTheEquator) {
  EXPECT_THROW(Seed000Curve(Ellipsoid::krasovsky(), {0.05, 1000, 100, 0.0, 1e-3}), InputError);
  EXPECT_THROW(Seed000Curve(Ellipsoid::krasovsky(), {0.05, 1000, 100, 1e-3, 0.04}), InputError);
}

}  // namespace
}  // namespace vizir
