// Curve routes: the spline passes through the points at height H, is parameterised by arc
// length with the analytic unit tangent, is C3 across the knots; curvature and its refusal.
#include "core/route/spline_route.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/earth/constants.hpp"
#include "core/route/geodesic_route.hpp"
#include "core/route/route_curvature.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

const std::vector<LatLonDeg> kPoints{{54.0, 36.0}, {54.5, 36.8}, {55.2, 37.1}, {55.6, 38.2}};

TEST(SplineRoute, PassesThroughThePointsAtTheHeight) {
  const Ellipsoid earth = Ellipsoid::wgs84();
  const auto route = SplineRoute::fromDegrees(earth, kPoints, 150.0);
  for (size_t i = 0; i < kPoints.size(); ++i) {
    const Eigen::Vector3d p = route->point_ecef_m(route->arcLengthOfPoint(i));
    const Eigen::Vector3d want =
        earth.toEcef_m({kPoints[i].lat_deg * kDegToRad, kPoints[i].lon_deg * kDegToRad, 150.0});
    EXPECT_LT((p - want).norm(), 1e-6) << i;
  }
  for (double s = 0; s < route->length_m(); s += 7919.0)
    EXPECT_NEAR(earth.toGeodetic(route->point_ecef_m(s)).h_m, 150.0, 1e-6);
}

TEST(SplineRoute, ArcLengthParameterAndUnitTangent) {
  const Ellipsoid earth = Ellipsoid::wgs84();
  const auto route = SplineRoute::fromDegrees(earth, kPoints, 0.0);
  EXPECT_GT(route->length_m(), 200e3);
  for (double s = 10.0; s < route->length_m() - 10.0; s += 3001.0) {
    const double d = 1.0;
    const Eigen::Vector3d fd = (route->point_ecef_m(s + d) - route->point_ecef_m(s - d)) / (2 * d);
    EXPECT_NEAR(route->tangent_ecef(s).norm(), 1.0, 1e-14);
    EXPECT_LT((fd - route->tangent_ecef(s)).norm(), 1e-7) << s;  // |dr/ds| = 1, tangent exact
  }
}

TEST(SplineRoute, IsC3AcrossTheKnots) {
  const Ellipsoid earth = Ellipsoid::wgs84();
  const auto route = SplineRoute::fromDegrees(earth, kPoints, 0.0);
  // Third derivative of r(s) by one-sided differences of the tangent on both sides of a knot:
  // equal to 1% (measured: |r'''| 2.2e-10 and 3.2e-10 1/m^2, jumps 2.6e-12 and 4.8e-12, the
  // differences' own error); a C2-only spline's third derivative jumps by its own size.
  auto third = [&](double s, double h) {
    const auto T = [&](double x) { return route->tangent_ecef(x); };
    return Eigen::Vector3d((T(s + 2 * h) - 2 * T(s + h) + T(s)) / (h * h));
  };
  for (size_t i = 1; i + 1 < kPoints.size(); ++i) {
    const double s = route->arcLengthOfPoint(i), h = 200.0;
    const Eigen::Vector3d left = third(s - 2 * h, h), right = third(s, h);
    EXPECT_LT((left - right).norm(), 0.02 * left.norm() + 1e-15) << i;
  }
}

TEST(RouteCurvature, GeodesicIsStraightAndCircleHasItsCurvature) {
  const Ellipsoid earth = Ellipsoid::wgs84();
  const GeodesicRoute g(earth, 0.9, 0.6, 0.92, 0.63, 0.0);
  EXPECT_LT(routeCurvature(g, earth).max_curvature_1_m, 2e-9);
  // Points on a small circle of radius 50 km about (0, 0): geodesic curvature ~ 1 / 50 km.
  const double r = 50e3, R = earth.a_m();
  std::vector<LatLonDeg> pts;
  for (int k = 0; k <= 12; ++k) {
    const double a = kPi * k / 12.0;
    pts.push_back({r / R * std::sin(a) * kRadToDeg, r / R * std::cos(a) * kRadToDeg});
  }
  const auto circle = SplineRoute::fromDegrees(earth, pts, 0.0);
  const double mid = 0.5 * circle->length_m();
  EXPECT_NEAR(std::abs(geodesicCurvature_1_m(*circle, earth, mid)) * r, 1.0, 0.01);
}

TEST(RouteCurvature, RefusalNamesThePlace) {
  const Ellipsoid earth = Ellipsoid::wgs84();
  // A sharp bend at the middle point (55.0, 37.0).
  const std::vector<LatLonDeg> pts{{54.0, 37.0}, {54.9, 37.0}, {55.0, 37.1}, {55.0, 38.0}};
  const auto route = SplineRoute::fromDegrees(earth, pts, 0.0);
  const CurvatureReport report = routeCurvature(*route, earth);
  EXPECT_GT(report.max_curvature_1_m, 2e-5);
  try {
    checkRouteCurvature(*route, earth, 1e-5);
    FAIL() << "expected a refusal";
  } catch (const NoSolutionError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("lat 5"), std::string::npos) << msg;
    EXPECT_NE(msg.find("lon 37"), std::string::npos) << msg;
    EXPECT_NE(msg.find("arc length"), std::string::npos) << msg;
    EXPECT_NE(msg.find("000 eq 12"), std::string::npos) << msg;
  }
  EXPECT_NO_THROW(checkRouteCurvature(*route, earth, 2.0 * report.max_curvature_1_m));
}

}  // namespace
}  // namespace vizir
