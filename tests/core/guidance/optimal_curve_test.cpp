// The optimal law (yaw minimising the reference array's edge residuals, 002 eq 5.1) on a curve
// route (000 §2): same centre line and speed as route following, no worse at the edges.
#include <gtest/gtest.h>

#include <cmath>

#include "core/guidance/guidance_plan.hpp"
#include "core/mission/mission_json.hpp"

namespace vizir {
namespace {

// The functional of 002 eq 5.1 (squared residuals at both edges), averaged over the route.
double meanFunctional(const GuidancePlan& plan, const RouteGuidance& r) {
  double sum = 0.0;
  int n = 0;
  for (double t = r.t0_s; t <= r.t1_s; t += 1.0, ++n) {
    const GuidanceSample s = plan.sample(r, t);
    sum += std::pow(s.residual_left.vx_m_s, 2) + std::pow(s.residual_left.vz_m_s, 2) +
           std::pow(s.residual_right.vx_m_s, 2) + std::pow(s.residual_right.vz_m_s, 2);
  }
  return sum / n;
}

}  // namespace

TEST(OptimalCurveRoute, KeepsTheCentreConditionsAndIsNoWorseAtTheEdges) {
  Mission m = loadMission(std::string(VIZIR_SOURCE_DIR) + "/tests/data/valid/curve.json");
  int k = -1;
  for (size_t i = 0; i < m.routes.size(); ++i)
    if (m.routes[i].kind == RouteKind::Curve) k = static_cast<int>(i);
  ASSERT_GE(k, 0);
  // An off-centre reference array: there the yaw has something to gain (for the central array
  // route following is already optimal to 1e-4: the yaw search ignores the yaw's own rate).
  m.routes[k].reference_array = static_cast<int>(m.camera.arrays.size()) - 1;
  ASSERT_NE(m.camera.arrays.back().x_mm, 0.0);
  GuidanceOptions only;
  only.only_route = k;
  const auto follow = GuidancePlan::compute(m, only);
  m.routes[k].law = LawKind::Optimal;
  const auto optimal = GuidancePlan::compute(m, only);
  const RouteGuidance& ro = optimal->routes().front();
  const RouteGuidance& rf = follow->routes().front();
  EXPECT_NEAR(ro.t1_s, rf.t1_s, 1e-6);  // same centre line at the same speed
  EXPECT_LE(meanFunctional(*optimal, ro), meanFunctional(*follow, rf) * (1 + 1e-9));
}

}  // namespace vizir
