// Law `optimal` on area strips and stereo looks (002 §5 as for orthodromic routes,
// core/guidance/optimal/optimal_path_law.hpp): each strip or look is the same route-following
// segment turned about its boresight by the yaw minimising eq 5.1 at the reference array's
// edges. Against the same route with law route_following: the boresight's ground point is the
// same at every sample (a rotation about the boresight moves no target), the residual at the
// edges is no worse at every sample, and the strips, looks and slews still join smoothly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/earth/constants.hpp"
#include "core/earth/ray_ellipsoid.hpp"
#include "core/guidance/guidance_plan.hpp"
#include "core/guidance/optimal/optimal_path_law.hpp"
#include "tests/core/guidance/route_test_support.hpp"

namespace vizir {
namespace {

using test::besideTrack;

RouteSpec areaRoute(const Mission& m, LawKind law) {
  RouteSpec area;
  area.kind = RouteKind::Area;
  area.law = law;
  area.start_s = 1000.0;
  area.duration_s = 400.0;
  area.polygon_deg = {besideTrack(m, 1100, -5e3, 0), besideTrack(m, 1100, 25e3, 5e3),
                      besideTrack(m, 1100, 20e3, 40e3), besideTrack(m, 1100, -8e3, 35e3)};
  return area;
}

RouteSpec stereoRoute(const Mission& m, LawKind law) {
  RouteSpec st;
  st.kind = RouteKind::Stereo;
  st.law = law;
  st.start_s = 1000.0;
  st.target_deg = besideTrack(m, 1100, 50e3);
  st.convergence_deg = 30.0;
  return st;
}

// The functional of 002 eq 5.1 at one sample: squared residuals at both edges.
double functional(const GuidanceSample& s) {
  return std::pow(s.residual_left.vx_m_s, 2) + std::pow(s.residual_left.vz_m_s, 2) +
         std::pow(s.residual_right.vx_m_s, 2) + std::pow(s.residual_right.vz_m_s, 2);
}

// The transverse part of eq 5.1: squared transverse residuals at both edges, (m/s)^2.
double transverse2(const GuidanceSample& s) {
  return std::pow(s.residual_left.vz_m_s, 2) + std::pow(s.residual_right.vz_m_s, 2);
}

// The larger edge's transverse residual, m/s.
double transverseMax(const GuidanceSample& s) {
  return std::max(std::abs(s.residual_left.vz_m_s), std::abs(s.residual_right.vz_m_s));
}

// Where the boresight meets the ellipsoid raised by the route height (not the law's own target).
Eigen::Vector3d boresightGround(const GuidancePlan& p, const RouteGuidance& r, double t) {
  const GuidanceSample g = p.sample(r, t);
  const Eigen::Vector3d bore = g.q_cam_from_ecef.toRotationMatrix().row(2).transpose();
  const RayIntersection hit = intersectRay(p.environment().ellipsoid(), g.ecef.r_m, bore, r.height_m);
  EXPECT_EQ(hit.hit, RayHit::Hit);
  return hit.point_ecef_m;
}

struct Comparison {
  int stretches = 0, samples = 0;
  double max_target_m = 0.0;           ///< boresight ground points, optimal vs route following
  double max_trans_ratio = 0.0;        ///< max of (Vz_L^2 + Vz_R^2), optimal / route following
  double max_j_ratio = 0.0;            ///< max J_optimal / J_route_following
  double max_edge_excess_m_s = 0.0;    ///< max(optimal - route following) of the larger edge |Vz|
  double trans_opt_m_s = 0.0, trans_rf_m_s = 0.0;  ///< worst over the route
  double max_yaw_rad = 0.0;
  double max_join_eps = 0.0, max_join_angle = 0.0;  ///< at every join of the optimal plan
};

Comparison compare(const Mission& base, const RouteSpec& follow, const RouteSpec& optimal) {
  Mission a = base, b = base;
  a.routes = {follow};
  b.routes = {optimal};
  const auto pf = GuidancePlan::compute(a);
  const auto po = GuidancePlan::compute(b);
  Comparison c;
  EXPECT_EQ(pf->routes().size(), po->routes().size());
  if (pf->routes().size() != po->routes().size()) return c;
  for (size_t i = 0; i < po->routes().size(); ++i) {
    const RouteGuidance& rf = pf->routes()[i];
    const RouteGuidance& ro = po->routes()[i];
    EXPECT_EQ(rf.route_index, ro.route_index);
    if (i > 0) {  // C2 joins: attitude, rate and acceleration continuous
      const RouteGuidance& prev = po->routes()[i - 1];
      const GuidanceSample x = po->sample(prev, ro.t0_s), y = po->sample(ro, ro.t0_s);
      EXPECT_NEAR(prev.t1_s, ro.t0_s, 1e-9);
      c.max_join_angle = std::max(c.max_join_angle, x.q_cam_from_ecef.angularDistance(y.q_cam_from_ecef));
      c.max_join_eps = std::max(c.max_join_eps, (x.eps_cam_eci_rad_s2 - y.eps_cam_eci_rad_s2).norm());
    }
    if (ro.route_index < 0) continue;
    ++c.stretches;
    const auto* law = dynamic_cast<const OptimalPathLaw*>(ro.law.get());
    EXPECT_TRUE(law) << "stretch " << i << " is not guided by the optimal law";
    // The same strip or look, at the same times.
    EXPECT_NEAR(ro.t0_s, rf.t0_s, 1e-9) << i;
    EXPECT_NEAR(ro.t1_s, rf.t1_s, 1e-9) << i;
    for (double t = ro.t0_s; t <= ro.t1_s; t += 0.5) {
      const GuidanceSample so = po->sample(ro, t), sf = pf->sample(rf, t);
      ++c.samples;
      c.max_target_m = std::max(c.max_target_m, (boresightGround(*po, ro, t) - boresightGround(*pf, rf, t)).norm());
      c.max_trans_ratio = std::max(c.max_trans_ratio, transverse2(so) / transverse2(sf));
      c.max_j_ratio = std::max(c.max_j_ratio, functional(so) / functional(sf));
      c.max_edge_excess_m_s = std::max(c.max_edge_excess_m_s, transverseMax(so) - transverseMax(sf));
      c.trans_opt_m_s = std::max(c.trans_opt_m_s, transverseMax(so));
      c.trans_rf_m_s = std::max(c.trans_rf_m_s, transverseMax(sf));
      if (law) c.max_yaw_rad = std::max(c.max_yaw_rad, std::abs(law->yawAt(t)));
    }
  }
  return c;
}

void report(const char* what, const Comparison& c) {
  std::printf("%s: %d stretches, %d samples; target moved %.2e m; optimal / route_following at a "
              "sample: transverse part of eq 5.1 <= %.8f, J <= %.8f; larger edge |Vz| worst %.4f vs "
              "%.4f mm/s (at a sample at most %.1e mm/s apart); max |yaw| %.4f deg; joins: %.1e rad, "
              "%.1e rad/s2\n",
              what, c.stretches, c.samples, c.max_target_m, c.max_trans_ratio, c.max_j_ratio,
              c.trans_opt_m_s * 1e3, c.trans_rf_m_s * 1e3, c.max_edge_excess_m_s * 1e3,
              c.max_yaw_rad * kRadToDeg, c.max_join_angle, c.max_join_eps);
}

void expectOptimalNoWorse(const Comparison& c) {
  EXPECT_GT(c.samples, 10);
  EXPECT_LT(c.max_target_m, 1e-3);                // the yaw moves no target
  // At every sample the functional the law minimises is no worse, and so is its transverse part
  // at the edges (sum of squares) to 1e-7: eq 5.1 trades it against the longitudinal part, and
  // for the central array, where route following is already within 0.001 deg of the optimal
  // yaw, the trade costs up to 2e-8 of it (measured); the larger edge alone may lose 4e-4 mm/s.
  EXPECT_LE(c.max_j_ratio, 1.0 + 1e-9);
  EXPECT_LE(c.max_trans_ratio, 1.0 + 1e-7);
  EXPECT_LT(c.max_join_angle, 1e-9);
  EXPECT_LT(c.max_join_eps, 1e-12);
}

TEST(OptimalAreaRoute, StripsKeepTheirTargetsAndAreNoWorseAtTheEdges) {
  for (int array : {0, 1}) {
    const Mission m = test::demoMission();
    RouteSpec rf = areaRoute(m, LawKind::RouteFollowing), opt = areaRoute(m, LawKind::Optimal);
    rf.reference_array = opt.reference_array = array;
    const Comparison c = compare(m, rf, opt);
    report(array ? "area, array b1" : "area, array pan", c);
    EXPECT_EQ(c.stretches, array ? 5 : 3);  // b1's swath is half pan's: narrower strips
    expectOptimalNoWorse(c);
  }
}

TEST(OptimalStereoRoute, LooksKeepTheirTargetsAndAreNoWorseAtTheEdges) {
  for (int array : {0, 1}) {
    const Mission m = test::demoMission();
    RouteSpec rf = stereoRoute(m, LawKind::RouteFollowing), opt = stereoRoute(m, LawKind::Optimal);
    rf.reference_array = opt.reference_array = array;
    const Comparison c = compare(m, rf, opt);
    report(array ? "stereo, array b1" : "stereo, array pan", c);
    EXPECT_EQ(c.stretches, 2);
    expectOptimalNoWorse(c);
  }
}

}  // namespace
}  // namespace vizir
