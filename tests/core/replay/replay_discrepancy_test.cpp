// Telemetry against the plan: noise-free telemetry of the demo plan gives ~zero, a telemetry
// with a known attitude bias and position offset gives exactly those.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/earth/constants.hpp"
#include "core/mission/mission_json.hpp"
#include "core/simulation/plan_reference.hpp"
#include "core/replay/replay_discrepancy.hpp"
#include "core/telemetry/synthesizer.hpp"

namespace vizir {
namespace {

constexpr double kArcsec = kPi / (180.0 * 3600.0);

/// Mission route 1 (the orthodromic one) in the plan (whose stretches include the slews).
const RouteGuidance& routes1(const GuidancePlan& plan) {
  for (const RouteGuidance& r : plan.routes())
    if (r.route_index == 1) return r;
  throw std::runtime_error("no route 1");
}

struct PlanDemo {
  Mission mission = loadMission(std::string(VIZIR_SOURCE_DIR) + "/resources/missions/demo.json");
  std::shared_ptr<const GuidancePlan> plan = GuidancePlan::compute(mission);
  Eigen::Quaterniond mount = cameraFromBody(mission.camera);
};

const PlanDemo& planDemo() {
  static const PlanDemo d;
  return d;
}

Telemetry planTelemetry(const Eigen::Quaterniond& bias, const Eigen::Vector3d& offset_m) {
  const PlanDemo& d = planDemo();
  const RouteGuidance& route = routes1(*d.plan);
  SynthOptions o;
  o.t0_s = route.t0_s;
  o.t1_s = route.t1_s;
  o.noise_position_m = o.noise_velocity_m_s = o.noise_attitude_arcsec = 0.0;
  auto truth = [&](double t) {
    TruthSample x;
    const GuidanceSample g = d.plan->sample(route, t);
    x.r_v_eci = std::make_pair(Eigen::Vector3d(g.eci.r_m + offset_m), g.eci.v_m_s);
    x.q_body_from_eci = bias * d.mount.conjugate() * g.q_cam_from_eci;
    return x;
  };
  return synthesizeTelemetry(truth, o, std::nullopt);
}

TEST(ReplayDiscrepancy, NoiseFreeTelemetryOfThePlanIsNearZero) {
  const PlanDemo& d = planDemo();
  ReplayOptions ro;
  ro.smooth = false;
  const TelemetryReplay rp = TelemetryReplay::build(planTelemetry(Eigen::Quaterniond::Identity(), {0, 0, 0}), ro);
  double att = 0, rate = 0, pos = 0;
  size_t n = 0;
  for (const Discrepancy& x : discrepancySeries(rp, *d.plan, d.mount, 0.37)) {
    ASSERT_TRUE(x.has_attitude && x.has_position) << x.t_s;
    att = std::max(att, x.attitude_angle_rad);
    rate = std::max(rate, x.rate_difference_rad_s);
    pos = std::max(pos, x.position_difference_m);
    ++n;
  }
  std::printf("[ figures ] noise-free plan telemetry vs plan (%zu samples): attitude %.3g\", rate %.3g rad/s, "
              "position %.3g m\n", n, att / kArcsec, rate, pos);
  EXPECT_GT(n, 100u);
  EXPECT_LT(att, 0.1 * kArcsec);
  EXPECT_LT(rate, 1e-5);
  EXPECT_LT(pos, 0.5);
}

TEST(ReplayDiscrepancy, ShowsAKnownBiasAndOffset) {
  const PlanDemo& d = planDemo();
  const Eigen::Quaterniond bias(Eigen::AngleAxisd(100.0 * kArcsec, Eigen::Vector3d(0, 0.6, 0.8)));
  ReplayOptions ro;
  ro.smooth = false;
  const TelemetryReplay rp = TelemetryReplay::build(planTelemetry(bias, {30.0, -40.0, 0.0}), ro);
  for (const Discrepancy& x : discrepancySeries(rp, *d.plan, d.mount, 5.3)) {
    ASSERT_TRUE(x.has_attitude && x.has_position);
    EXPECT_NEAR(x.attitude_angle_rad / kArcsec, 100.0, 0.1);
    EXPECT_LT((x.attitude_error_body_rad / kArcsec - Eigen::Vector3d(0, 60, 80)).norm(), 0.2);
    EXPECT_NEAR(x.position_difference_m, 50.0, 0.5);
    EXPECT_LT(x.rate_difference_rad_s, 1e-5);  // a constant bias does not change the rate
  }
}

TEST(ReplayDiscrepancy, NothingOutsideThePlan) {
  const PlanDemo& d = planDemo();
  ReplaySample s;
  s.t_s = d.plan->routes().back().t1_s + 1000.0;
  s.has_attitude = s.has_position = true;
  const Discrepancy x = discrepancyAt(s, *d.plan, d.mount);
  EXPECT_FALSE(x.has_attitude || x.has_position);
  EXPECT_EQ(planStretchAt(*d.plan, s.t_s), nullptr);
}

}  // namespace
}  // namespace vizir
