#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>

#include "core/mission/mission_json.hpp"
#include "core/simulation/plan_reference.hpp"
#include "core/simulation/route_simulation.hpp"
#include "core/simulation/sim_csv.hpp"

namespace vizir {
namespace {

std::string demoPath() { return std::string(VIZIR_SOURCE_DIR) + "/resources/missions/demo.json"; }

struct Demo {
  Mission mission = loadMission(demoPath());
  std::shared_ptr<const GuidancePlan> plan = GuidancePlan::compute(mission);
};

const Demo& demo() {
  static const Demo d;
  return d;
}

// The plan's stretch of imaging route k (the plan also holds the slews between routes).
const RouteGuidance& imagingRoute(const GuidancePlan& plan, int k) {
  for (const RouteGuidance& r : plan.routes())
    if (r.route_index == k) return r;
  throw std::out_of_range("no route " + std::to_string(k));
}

TEST(PlanReference, IsTheGuidanceInBodyAxesThroughTheMount) {
  const Demo& d = demo();
  const RouteGuidance& route = imagingRoute(*d.plan, 1);
  const Eigen::Quaterniond mount = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  const double t = route.t0_s + 17.3;
  const ReferenceAttitude ref = routeReferenceAt(*d.plan, route, mount, t);
  const GuidanceSample g = d.plan->sample(route, t);
  EXPECT_LT((mount * ref.q_body_from_eci).angularDistance(g.q_cam_from_eci), 1e-12);
  EXPECT_LT((mount * ref.w_body_eci_rad_s - g.w_cam_eci_rad_s).norm(), 1e-15);
  EXPECT_LT((mount * ref.eps_body_eci_rad_s2 - g.eps_cam_eci_rad_s2).norm(), 1e-17);
  // The reference's rate is the derivative of its attitude (q' = -1/2 (0, w) (x) q).
  const double h = 1e-3;
  const Eigen::Quaterniond qa = routeReferenceAt(*d.plan, route, mount, t - h).q_body_from_eci;
  const Eigen::Quaterniond qb = routeReferenceAt(*d.plan, route, mount, t + h).q_body_from_eci;
  const Eigen::Quaterniond dq = qb * qa.conjugate();  // exp(-w 2h / 2)
  EXPECT_LT((-2.0 * dq.vec() / (2 * h) - ref.w_body_eci_rad_s).norm(), 1e-9);
}

// 000 §3.3: from an aligned start, the simulated errors stay within the analytic bounds at every
// sample where no torque saturates. Orthodromic route of the demo mission, every disturbance
// of the scenario, dead band 1e-7 N m, default gains (bandwidth 0.1 Hz, damping 0.9).
TEST(RouteSimulation, ErrorsStayWithinTheAnalyticBoundsOnTheDemoRoute) {
  const Demo& d = demo();
  for (int k : {0, 1, 2}) {
    const RouteSimulation s = simulateRoute(d.mission, *d.plan, imagingRoute(*d.plan, k));
    const double att_bound = s.analysis.bounds.attitudeNorm_rad();
    const double rate_bound = s.analysis.bounds.rateNorm_rad_s();
    std::printf("route %d: max attitude %.3e rad (bound %.3e), max rate %.3e rad/s (bound %.3e), "
                "saturated %.3f, pointing %.3f m (estimate %.3f)\n",
                k, s.figures.max_attitude_error_rad, att_bound, s.figures.max_rate_error_rad_s, rate_bound,
                s.figures.saturated_fraction, s.figures.max_pointing_error_m, s.analysis.pointing_error_estimate_m);
    ASSERT_GT(s.rows.size(), 100u);
    for (const SimRow& r : s.rows) {
      if (r.loop.saturated) continue;
      EXPECT_LE(r.loop.attitude_error_rad, att_bound) << "t = " << r.loop.t_s;
      EXPECT_LE(r.loop.rate_error_rad_s, rate_bound) << "t = " << r.loop.t_s;
    }
    EXPECT_LE(s.figures.max_pointing_error_m, s.analysis.pointing_error_estimate_m);
  }
}

TEST(RouteSimulation, WithoutErrorsTheActualAttitudeIsTheGuidance) {
  // A huge torque limit, no disturbances, no dead band: the loop tracks the guidance to the
  // feed-forward's zero-order hold, so the rows reproduce the guidance's values.
  Mission m = demo().mission;
  m.spacecraft.max_torque_N_m = 10.0;
  m.spacecraft.min_torque_N_m = 0.0;
  m.disturbances.gravity_gradient = m.disturbances.aerodynamic = false;
  const auto plan = GuidancePlan::compute(m, GuidanceOptions::routeOnly(1));
  const RouteSimulation s = simulateRoute(m, *plan, plan->routes()[0]);
  for (const SimRow& r : s.rows) {
    const GuidanceSample g = plan->sample(plan->routes()[0], r.loop.t_s);
    EXPECT_LT(r.actual.q_cam_from_ecef.angularDistance(g.q_cam_from_ecef), 1e-6);
    EXPECT_LT(r.pointing_error_m, 1.0);
  }
  EXPECT_LT(s.figures.max_imv_long_error_m_s, 1e-6);
  const std::string text = simCsvRow(s.rows[0], plan->environment().camera()).text();
  EXPECT_EQ(simCsvColumns().size(), static_cast<size_t>(std::count(text.begin(), text.end(), ',') + 1));
}

TEST(RouteSimulation, InitialErrorsAreCorrectedAndCancelStops) {
  Mission m = demo().mission;
  m.simulation.initial_attitude_error_deg = {0.2, -0.1, 0.05};
  const auto plan = GuidancePlan::compute(m, GuidanceOptions::routeOnly(1));
  const RouteSimulation s = simulateRoute(m, *plan, plan->routes()[0]);
  EXPECT_NEAR(s.rows.front().loop.attitude_error_rad, std::sqrt(0.2 * 0.2 + 0.01 + 0.0025) * M_PI / 180, 1e-9);
  EXPECT_LT(s.rows.back().loop.attitude_error_rad, 1e-5);
  std::atomic<bool> cancel{true};
  EXPECT_THROW(simulateRoute(m, *plan, plan->routes()[0], {}, Progress{{}, &cancel}), Cancelled);
}

TEST(RouteSimulation, UnstableGainsAreInputErrors) {
  Mission m = demo().mission;
  m.controller.bandwidth_hz = std::nullopt;
  m.controller.damping = std::nullopt;
  m.controller.k_a_N_m = 100.0;
  m.controller.k_w_N_m_s = 1.0;
  const auto plan = GuidancePlan::compute(m, GuidanceOptions::routeOnly(1));
  try {
    simulateRoute(m, *plan, plan->routes()[0]);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unstable with controller.period_s"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vizir
