// curve, multi-leg orthodromic, area and stereo routes through the guidance plan.
#include <gtest/gtest.h>

#include <cmath>

#include "core/guidance/area_strips.hpp"
#include "core/guidance/guidance_plan.hpp"
#include "core/guidance/stereo_pair.hpp"
#include "core/util/errors.hpp"
#include "tests/core/guidance/route_test_support.hpp"

namespace vizir {
namespace {

using test::besideTrack;

int countKind(const GuidancePlan& p, int index) {
  int n = 0;
  for (const auto& r : p.routes()) n += r.route_index == index;
  return n;
}

TEST(CurveRoute, FollowsTheSplineWithTheCurvatureReported) {
  Mission m = test::demoMission();
  m.routes = {test::pathRoute(RouteKind::Curve, 1100.0,
                              {besideTrack(m, 1100, 20e3), besideTrack(m, 1100, 25e3, 80e3),
                               besideTrack(m, 1100, 22e3, 160e3), besideTrack(m, 1100, 27e3, 240e3)})};
  const auto plan = GuidancePlan::compute(m);
  ASSERT_EQ(plan->routes().size(), 1u);
  const RouteGuidance& r = plan->routes()[0];
  EXPECT_GT(r.max_curvature_1_m, 1e-7);
  EXPECT_LT(r.max_curvature_1_m, r.curvature_limit_1_m);
  EXPECT_GT(r.t1_s - r.t0_s, 20.0);
  // The boresight is on the curve with no transverse and V* longitudinal IMV at the centre.
  for (double t = r.t0_s; t <= r.t1_s; t += 1.0) {
    const GuidanceSample g = plan->sample(r, t);
    EXPECT_LT(std::abs(g.residual_centre.vz_m_s), 1e-6) << t;
    EXPECT_LT(std::abs(g.residual_centre.vx_m_s), 1e-6) << t;
  }
}

TEST(CurveRoute, BeyondEq12IsAWarningWithThePlaceNotARefusal) {
  Mission m = test::demoMission();
  m.spacecraft.max_torque_N_m = 1e-6;  // limit ~3e-7 1/m: a 10 km-radius bend is far beyond
  m.routes = {test::pathRoute(RouteKind::Curve, 1100.0,
                              {besideTrack(m, 1100, 0.0), besideTrack(m, 1100, 0.0, 50e3),
                               besideTrack(m, 1100, 10e3, 60e3), besideTrack(m, 1100, 60e3, 60e3)})};
  // 000 eq 12 is a rough estimate of what can certainly be imaged: the guidance is computed and
  // warned about (the actuators' check, core/planning, is what refuses).
  const auto plan = GuidancePlan::compute(m);
  const RouteGuidance& r = plan->routes().front();
  EXPECT_GT(r.max_curvature_1_m, r.curvature_limit_1_m);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("000 eq 12"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("m along it"), std::string::npos) << r.warnings[0];
}

TEST(OrthodromicLegs, ThreePointsAreTwoLegsJoinedByASlew) {
  Mission m = test::demoMission();
  m.routes = {test::pathRoute(RouteKind::Orthodromic, 1100.0,
                              {besideTrack(m, 1100, -20e3), besideTrack(m, 1100, -20e3, 60e3),
                               besideTrack(m, 1100, 30e3, 250e3)})};
  const auto plan = GuidancePlan::compute(m);
  ASSERT_EQ(plan->routes().size(), 3u);
  EXPECT_EQ(countKind(*plan, 0), 2);
  EXPECT_EQ(plan->routes()[1].route_index, -1);
  for (size_t i = 1; i < 3; ++i) {
    const GuidanceSample a = plan->sample(plan->routes()[i - 1], plan->routes()[i].t0_s);
    const GuidanceSample b = plan->sample(plan->routes()[i], plan->routes()[i].t0_s);
    EXPECT_LT((a.eps_cam_eci_rad_s2 - b.eps_cam_eci_rad_s2).norm(), 1e-13);
  }
}

// Focal-plane crossing of a ground point during a stretch: true if it crosses the array's line
// (x = x_c) inside the array (|z - z_c| <= lambda).
bool crossesArray(const GuidancePlan& plan, const RouteGuidance& r, const Eigen::Vector3d& P) {
  const Camera& cam = plan.environment().camera();
  const DetectorArray& arr = cam.arrays[r.reference_array];
  auto focal = [&](double t, double* z) {
    const GuidanceSample g = plan.sample(r, t);
    const Eigen::Vector3d p = g.q_cam_from_ecef.toRotationMatrix() * (P - g.ecef.r_m);
    *z = -cam.focal_length_m * p.y() / p.z();
    return -cam.focal_length_m * p.x() / p.z() - arr.centre.x_m;
  };
  double z = 0, prev_z = 0;
  double prev = focal(r.t0_s, &prev_z);
  for (double t = r.t0_s + 0.05; t <= r.t1_s + 1e-9; t += 0.05) {
    const double x = focal(t, &z);
    if ((prev <= 0) != (x <= 0)) {
      const double zc = prev_z + (z - prev_z) * prev / (prev - x);
      if (std::abs(zc - arr.centre.z_m) <= arr.half_length_m) return true;
    }
    prev = x;
    prev_z = z;
  }
  return false;
}

TEST(AreaRoute, StripsCoverEveryVertexInTimeOrder) {
  Mission m = test::demoMission();
  RouteSpec area;
  area.kind = RouteKind::Area;
  area.law = LawKind::RouteFollowing;
  area.start_s = 1000.0;
  area.duration_s = 400.0;
  area.polygon_deg = {besideTrack(m, 1100, -5e3, 0), besideTrack(m, 1100, 25e3, 5e3),
                      besideTrack(m, 1100, 20e3, 40e3), besideTrack(m, 1100, -8e3, 35e3)};
  m.routes = {area};
  const auto plan = GuidancePlan::compute(m);
  const int strips = countKind(*plan, 0);
  EXPECT_EQ(strips, 3);  // 33 km across, 14.9 km strips with 10% overlap
  EXPECT_EQ(static_cast<int>(plan->routes().size()), 2 * strips - 1);
  for (size_t i = 1; i < plan->routes().size(); ++i)
    EXPECT_NEAR(plan->routes()[i].t0_s, plan->routes()[i - 1].t1_s, 1e-9);
  const Ellipsoid& e = plan->environment().ellipsoid();
  for (const LatLonDeg& v : area.polygon_deg) {
    const Eigen::Vector3d P = e.toEcef_m({v.lat_deg * kDegToRad, v.lon_deg * kDegToRad, 0.0});
    bool covered = false;
    for (const RouteGuidance& r : plan->routes())
      if (r.route_index == 0 && crossesArray(*plan, r, P)) covered = true;
    EXPECT_TRUE(covered) << v.lat_deg << " " << v.lon_deg;
  }
}

TEST(StereoRoute, TwoLooksWithTheConvergenceAngle) {
  Mission m = test::demoMission();
  RouteSpec st;
  st.kind = RouteKind::Stereo;
  st.law = LawKind::RouteFollowing;
  st.start_s = 1000.0;
  st.target_deg = besideTrack(m, 1100, 50e3);
  st.convergence_deg = 30.0;
  m.routes = {st};
  const auto plan = GuidancePlan::compute(m);
  ASSERT_EQ(plan->routes().size(), 3u);
  EXPECT_EQ(plan->routes()[1].route_index, -1);
  const Ellipsoid& e = plan->environment().ellipsoid();
  const Eigen::Vector3d T =
      e.toEcef_m({st.target_deg.lat_deg * kDegToRad, st.target_deg.lon_deg * kDegToRad, 0.0});
  // Each look: the time the boresight is closest to the target (golden section), its direction.
  std::vector<Eigen::Vector3d> sight;
  for (size_t k : {0u, 2u}) {
    const RouteGuidance& r = plan->routes()[k];
    auto miss = [&](double t) {
      const GuidanceSample g = plan->sample(r, t);
      const Eigen::Vector3d b = g.q_cam_from_ecef.toRotationMatrix().row(2).transpose();
      return b.cross((T - g.ecef.r_m).normalized()).norm();
    };
    double a = r.t0_s, b = r.t1_s;
    for (int i = 0; i < 80; ++i) {
      const double x1 = b - 0.618 * (b - a), x2 = a + 0.618 * (b - a);
      (miss(x1) < miss(x2) ? b : a) = miss(x1) < miss(x2) ? x2 : x1;
    }
    const double t = 0.5 * (a + b);
    EXPECT_LT(miss(t) * 600e3, 1.0) << "the target is on the boresight within 1 m";
    sight.push_back(plan->sample(r, t).q_cam_from_ecef.toRotationMatrix().row(2).transpose());
  }
  const double angle = std::acos(std::clamp(sight[0].dot(sight[1]), -1.0, 1.0)) * kRadToDeg;
  EXPECT_NEAR(angle, 30.0, 1e-3);
}

}  // namespace
}  // namespace vizir
