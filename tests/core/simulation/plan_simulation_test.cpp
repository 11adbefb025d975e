// One closed loop over the whole demo mission through its slews (route_simulation.hpp): rows on
// slews carry route -1, the simulated attitude is continuous across every join, and a route
// after a slew starts from the tracking errors the loop carried, not from the initial errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/earth/constants.hpp"
#include "core/mission/mission_json.hpp"
#include "core/simulation/mission_figures.hpp"
#include "core/simulation/plan_reference.hpp"
#include "core/simulation/route_simulation.hpp"
#include "core/simulation/sim_summary.hpp"

namespace vizir {
namespace {

struct DemoRun {
  Mission mission;
  std::shared_ptr<const GuidancePlan> plan;
  std::vector<RouteSimulation> sims;
  DemoRun() {
    mission = loadMission(std::string(VIZIR_SOURCE_DIR) + "/resources/missions/demo.json");
    mission.simulation.initial_attitude_error_deg = {0.05, -0.03, 0.02};
    plan = GuidancePlan::compute(mission);
    sims = simulatePlan(mission, *plan);
  }
};

const DemoRun& run() {
  static const DemoRun r;
  return r;
}

// First stretch after a slew (an imaging route), or -1.
int routeAfterSlew(const std::vector<RouteSimulation>& sims) {
  for (size_t i = 1; i < sims.size(); ++i)
    if (sims[i - 1].slew() && !sims[i].slew()) return static_cast<int>(i);
  return -1;
}

TEST(PlanSimulation, OneStretchPerPlanEntryAndSlewRowsAreRouteMinusOne) {
  const DemoRun& d = run();
  ASSERT_EQ(d.sims.size(), d.plan->routes().size());
  int slews = 0;
  for (size_t i = 0; i < d.sims.size(); ++i) {
    const RouteSimulation& s = d.sims[i];
    EXPECT_EQ(s.route_index, d.plan->routes()[i].route_index);
    if (s.slew()) ++slews;
    ASSERT_FALSE(s.rows.empty()) << s.name;
    for (const SimRow& r : s.rows) {
      EXPECT_EQ(r.actual.route, s.route_index);
      EXPECT_GE(r.loop.t_s, s.t0_s - 1e-9);
      EXPECT_LE(r.loop.t_s, s.t1_s + 1e-9);
    }
  }
  EXPECT_EQ(slews, 2);  // three routes, two slews
  // The rows of consecutive stretches are one output step apart across the join.
  for (size_t i = 1; i < d.sims.size(); ++i)
    EXPECT_NEAR(d.sims[i].rows.front().loop.t_s - d.sims[i - 1].rows.back().loop.t_s, 0.1, 1e-9);
}

TEST(PlanSimulation, AttitudeIsContinuousAcrossEveryJoin) {
  const DemoRun& d = run();
  for (size_t i = 1; i < d.sims.size(); ++i) {
    const ClosedLoopSample& a = d.sims[i - 1].rows.back().loop;
    const ClosedLoopSample& b = d.sims[i].rows.front().loop;
    const double dt = b.t_s - a.t_s;
    // Across one output step the body turns by |w| dt to second order: no jump, no reset.
    const double turned = b.q_body_from_eci.angularDistance(a.q_body_from_eci);
    const double expected = 0.5 * (a.w_body_eci_rad_s + b.w_body_eci_rad_s).norm() * dt;
    const double second_order = 0.5 * std::max(a.eps_body_eci_rad_s2.norm(), b.eps_body_eci_rad_s2.norm()) * dt * dt;
    std::printf("join %zu at %.1f s: turned %.6e rad, |w| dt %.6e rad, rate step %.3e rad/s, error %.3e -> %.3e rad\n",
                i, b.t_s, turned, expected, (b.w_body_eci_rad_s - a.w_body_eci_rad_s).norm(), a.attitude_error_rad,
                b.attitude_error_rad);
    EXPECT_NEAR(turned, expected, second_order + 1e-9);
    EXPECT_LE((b.w_body_eci_rad_s - a.w_body_eci_rad_s).norm(),
              std::max(a.eps_body_eci_rad_s2.norm(), b.eps_body_eci_rad_s2.norm()) * dt * 1.5 + 1e-9);
  }
}

TEST(PlanSimulation, RouteAfterASlewStartsFromTheCarriedTrackingErrors) {
  const DemoRun& d = run();
  const int k = routeAfterSlew(d.sims);
  ASSERT_GT(k, 0);
  const double initial_rad = std::sqrt(0.05 * 0.05 + 0.03 * 0.03 + 0.02 * 0.02) * kDegToRad;
  // The plan's first row has the initial error; the route after the slew does not restart from it.
  EXPECT_NEAR(d.sims.front().rows.front().loop.attitude_error_rad, initial_rad, 1e-9);
  const ClosedLoopSample& before = d.sims[k - 1].rows.back().loop;
  const ClosedLoopSample& start = d.sims[k].rows.front().loop;
  EXPECT_LT(start.attitude_error_rad, 0.1 * initial_rad);
  // The error at the route's start continues the slew's (one step later), not a reset.
  // |d|alpha|/dt| <= |omega - A omega_ref|: over one step the angle moves by about rate * dt.
  EXPECT_NEAR(start.attitude_error_rad, before.attitude_error_rad,
              1.5 * std::max(before.rate_error_rad_s, start.rate_error_rad_s) * 0.1 + 1e-9);
  // Simulated alone, the same route starts from the initial error instead.
  const RouteSimulation alone = simulateRoute(d.mission, *d.plan, d.plan->routes()[k]);
  EXPECT_NEAR(alone.rows.front().loop.attitude_error_rad, initial_rad, 1e-9);
  std::printf("route %d starts with %.3e rad carried (alone: %.3e rad)\n", d.sims[k].route_index,
              start.attitude_error_rad, alone.rows.front().loop.attitude_error_rad);
}

TEST(PlanSimulation, PointingErrorIsTheGeodesicDistanceOfTheGroundPoints) {
  const DemoRun& d = run();
  const Ellipsoid& earth = d.plan->environment().ellipsoid();
  long checked = 0;
  for (const RouteSimulation& s : d.sims) {
    if (s.slew()) continue;
    const RouteGuidance& route = *std::find_if(d.plan->routes().begin(), d.plan->routes().end(),
                                               [&](const RouteGuidance& r) { return r.t0_s == s.t0_s; });
    for (size_t i = 0; i < s.rows.size(); i += 97) {
      const SimRow& r = s.rows[i];
      if (std::isnan(r.pointing_error_m)) continue;
      const GuidanceSample g = d.plan->sample(route, r.loop.t_s);
      // Foot points on the ellipsoid: the chord between them is shorter than the geodesic by
      // s^3 / (24 R^2) at most, far below a millimetre for these distances.
      Geodetic pa = r.actual.target, pg = g.target;
      pa.h_m = pg.h_m = 0.0;
      const double chord_m = (earth.toEcef_m(pa) - earth.toEcef_m(pg)).norm();
      EXPECT_GE(r.pointing_error_m, chord_m - 1e-6);
      EXPECT_NEAR(r.pointing_error_m, chord_m, 1e-3);
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
}

TEST(MissionFigures, SaturationIsWeightedByDurationAndSlewsLeaveImageFiguresOut) {
  std::vector<RouteSimulation> s(3);
  s[0].route_index = 0, s[0].t0_s = 0, s[0].t1_s = 10;
  s[1].route_index = -1, s[1].t0_s = 10, s[1].t1_s = 40;
  s[2].route_index = 1, s[2].t0_s = 40, s[2].t1_s = 100;
  s[0].figures.saturated_fraction = 1.0;
  s[1].figures.saturated_fraction = 0.5;
  s[2].figures.saturated_fraction = 0.0;
  s[0].figures.max_pointing_error_m = 3.0;
  s[1].figures.max_pointing_error_m = 5000.0;
  s[2].figures.max_pointing_error_m = 4.0;
  s[1].figures.max_attitude_error_rad = 0.1;
  s[2].figures.max_attitude_error_rad = 1e-5;
  s[1].figures.max_wheel_momentum_N_m_s = 0.2;
  s[0].figures.boresight_missed_fraction = 0.7;
  const SimFigures f = missionFigures(s);
  EXPECT_DOUBLE_EQ(f.saturated_fraction, (10.0 + 15.0) / 100.0);  // the worst stretch says 1
  EXPECT_DOUBLE_EQ(f.max_pointing_error_m, 4.0);
  EXPECT_DOUBLE_EQ(f.max_attitude_error_rad, 1e-5);
  EXPECT_DOUBLE_EQ(f.max_wheel_momentum_N_m_s, 0.2);
  EXPECT_DOUBLE_EQ(f.boresight_missed_fraction, 0.7 * 10.0 / 70.0);
  const nlohmann::json j = simulationSummaryJson(s);
  EXPECT_DOUBLE_EQ(j["saturated_fraction"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(j["max_pointing_error_m"].get<double>(), 4.0);
  ASSERT_EQ(j["routes"].size(), 3u);
  EXPECT_TRUE(j["routes"][1]["slew"].get<bool>());
  EXPECT_EQ(j["routes"][1]["route"].get<int>(), -1);
  EXPECT_FALSE(j["routes"][1].contains("bound_attitude_error_arcsec"));
  EXPECT_TRUE(j["routes"][2].contains("bound_attitude_error_arcsec"));
  EXPECT_TRUE(j.contains("figures_scope"));
}

TEST(PlanReference, FollowsTheStretchCoveringTheTime) {
  const DemoRun& d = run();
  std::vector<const RouteGuidance*> st;
  for (const RouteGuidance& r : d.plan->routes()) st.push_back(&r);
  EXPECT_EQ(stretchIndexAt(st, st.front()->t0_s - 5.0), 0u);
  EXPECT_EQ(stretchIndexAt(st, st.back()->t1_s + 5.0), st.size() - 1);
  for (size_t i = 1; i < st.size(); ++i) {
    EXPECT_EQ(stretchIndexAt(st, st[i]->t0_s), i);
    EXPECT_EQ(stretchIndexAt(st, st[i]->t0_s - 1e-3), i - 1);
  }
  // At a join the reference of either side is the same (C2 slews).
  const Eigen::Quaterniond mount = cameraFromBody(d.mission.camera);
  for (size_t i = 1; i < st.size(); ++i) {
    const double t = st[i]->t0_s;
    const ReferenceAttitude a = routeReferenceAt(*d.plan, *st[i - 1], mount, t);
    const ReferenceAttitude b = planReference(*d.plan, st, mount)(t);
    EXPECT_LT(a.q_body_from_eci.angularDistance(b.q_body_from_eci), 1e-9);
    EXPECT_LT((a.w_body_eci_rad_s - b.w_body_eci_rad_s).norm(), 1e-9);
  }
}

}  // namespace
}  // namespace vizir
