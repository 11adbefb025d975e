// Slews in the guidance plan: route -1 stretches between consecutive routes, C2 at the joins,
// within the rate and torque limits; a gap too short says how much time is missing.
#include <gtest/gtest.h>

#include "core/guidance/guidance_plan.hpp"
#include "core/guidance/slew.hpp"
#include "core/util/errors.hpp"
#include "tests/core/guidance/route_test_support.hpp"

namespace vizir {
namespace {

void expectContinuousJoins(const GuidancePlan& plan) {
  const auto& r = plan.routes();
  for (size_t i = 1; i < r.size(); ++i) {
    ASSERT_NEAR(r[i - 1].t1_s, r[i].t0_s, 1e-9) << "stretches must be contiguous at " << i;
    const GuidanceSample a = plan.sample(r[i - 1], r[i].t0_s), b = plan.sample(r[i], r[i].t0_s);
    EXPECT_LT(a.q_cam_from_eci.angularDistance(b.q_cam_from_eci), 1e-12) << i;
    EXPECT_LT((a.w_cam_eci_rad_s - b.w_cam_eci_rad_s).norm(), 1e-13) << i;
    EXPECT_LT((a.eps_cam_eci_rad_s2 - b.eps_cam_eci_rad_s2).norm(), 1e-13) << i;
    // And just across the join: the difference quotient of w on both sides agrees with eps.
    const double h = 1e-3, t = r[i].t0_s;
    const GuidanceSample before = plan.sample(r[i - 1], t - h), after = plan.sample(r[i], t + h);
    const Eigen::Vector3d eps_fd = (after.w_cam_eci_rad_s - before.w_cam_eci_rad_s) / (2 * h);
    EXPECT_LT((eps_fd - a.eps_cam_eci_rad_s2).norm(), 1e-7) << i;
  }
}

TEST(SlewPlan, DemoMissionHasContinuousSlewsWithinLimits) {
  const Mission m = test::demoMission();
  const auto plan = GuidancePlan::compute(m);
  const auto& r = plan->routes();
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(r[0].route_index, 0);
  EXPECT_EQ(r[1].route_index, -1);
  EXPECT_EQ(r[2].route_index, 1);
  EXPECT_EQ(r[3].route_index, -1);
  EXPECT_EQ(r[4].route_index, 2);
  expectContinuousJoins(*plan);
  const SlewLimits lim = SlewLimits::fromMission(m);
  double worst_torque = 0.0, worst_rate = 0.0;
  for (const RouteGuidance& s : r) {
    if (s.route_index != -1) continue;
    for (double t = s.t0_s; t <= s.t1_s; t += 0.05) {
      const GuidanceSample g = plan->sample(s, t);
      const Eigen::Vector3d w = lim.R_body_from_cam * g.w_cam_eci_rad_s;
      const Eigen::Vector3d e = lim.R_body_from_cam * g.eps_cam_eci_rad_s2;
      worst_rate = std::max(worst_rate, w.norm());
      worst_torque = std::max(worst_torque, (lim.inertia_kg_m2 * e + w.cross(lim.inertia_kg_m2 * w)).norm());
    }
  }
  EXPECT_LE(worst_rate, *lim.max_rate_rad_s);
  EXPECT_LE(worst_torque, 1.001 * lim.max_torque_N_m);  // 0.1%: track interpolation vs the checks
  EXPECT_GT(worst_torque, 0.0);
}

TEST(SlewPlan, GapTooShortSaysHowMuchTimeIsMissing) {
  Mission m = test::demoMission();
  m.routes[1].start_s = 620.0;  // 5 s after the first route
  m.routes[1].duration_s.reset();
  m.routes.resize(2);
  try {
    GuidancePlan::compute(m);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("no slew between /routes/0"), std::string::npos) << msg;
    EXPECT_NE(msg.find("s more than the gap of 5 s"), std::string::npos) << msg;
  }
}

TEST(SlewPlan, MinimumDurationIsTheBoundary) {
  Mission m = test::demoMission();
  m.routes.resize(2);
  const auto plan = GuidancePlan::compute(m);
  const RouteGuidance& a = plan->routes()[0];
  const RouteGuidance& b = plan->routes()[2];
  const SlewLimits lim = SlewLimits::fromMission(m);
  const SlewEnd from{a.t1_s, a.track.at(a.t1_s)}, to{b.t0_s, b.track.at(b.t0_s)};
  const double need = minimumSlewDuration_s(plan->environment(), from, to, lim);
  EXPECT_LT(need, b.t0_s - a.t1_s);
  SlewEnd shorter = to, longer = to;
  shorter.t_s = from.t_s + 0.99 * need;
  longer.t_s = from.t_s + need;
  EXPECT_FALSE(Slew(plan->environment(), from, shorter).peaks(lim).within(lim));
  EXPECT_TRUE(Slew(plan->environment(), from, longer).peaks(lim).within(lim));
}

}  // namespace
}  // namespace vizir
