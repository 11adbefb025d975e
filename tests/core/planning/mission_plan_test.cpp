// core/planning: one computation for the command line and the window; routes in any
// order; each route stands alone; eq 12 warns, the actuators refuse; a drawn route's start.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/mission/mission_json.hpp"
#include "core/planning/mission_plan.hpp"
#include "core/planning/plan_output.hpp"
#include "core/planning/route_start.hpp"
#include "core/util/errors.hpp"
#include "tests/core/guidance/route_test_support.hpp"

namespace vizir {
namespace {

using test::besideTrack;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// A track route whose sight misses the Earth (roll 80 deg from 600 km).
RouteSpec offTheEarth(double start_s) {
  RouteSpec r;
  r.kind = RouteKind::Track;
  r.law = LawKind::Alignment;
  r.name = "off the Earth";
  r.start_s = start_s;
  r.duration_s = 20.0;
  r.start_roll_deg = 80.0;
  return r;
}

TEST(MissionPlan, RoutesInAnyOrderKeepTheirIndexAndFollowTheStartTimes) {
  const Mission m = test::demoMission();
  Mission reversed = m;
  std::reverse(reversed.routes.begin(), reversed.routes.end());
  EXPECT_TRUE(validateMission(reversed, "r").empty());
  PlanningOptions opt;
  opt.simulate = false;
  const MissionPlan a = computeMissionPlan(m, opt), b = computeMissionPlan(reversed, opt);
  ASSERT_TRUE(a.plan && b.plan);
  const auto& sa = a.plan->routes();
  const auto& sb = b.plan->routes();
  ASSERT_EQ(sa.size(), sb.size());
  const int n = static_cast<int>(m.routes.size());
  for (size_t i = 0; i < sa.size(); ++i) {
    EXPECT_EQ(sa[i].t0_s, sb[i].t0_s);
    EXPECT_EQ(sa[i].t1_s, sb[i].t1_s);
    // The file's index: route k of the demo is route n-1-k of the reversed file.
    EXPECT_EQ(sb[i].route_index, sa[i].route_index < 0 ? -1 : n - 1 - sa[i].route_index);
    if (i > 0) {
      EXPECT_LE(sb[i - 1].t1_s, sb[i].t0_s + 1e-9);
    }
    // Same attitude at the middle of each stretch.
    const double t = 0.5 * (sa[i].t0_s + sa[i].t1_s);
    EXPECT_LT(a.plan->sample(sa[i], t).q_cam_from_eci.angularDistance(b.plan->sample(sb[i], t).q_cam_from_eci), 1e-12);
  }
  EXPECT_EQ(b.routes[0].first_stretch, a.routes[n - 1].first_stretch);
}

TEST(MissionPlan, OverlappingRoutesAreRefusedNamingBothPointers) {
  Mission m = test::demoMission();
  m.routes[2].start_s = 560.0;  // inside route 0 (535-615 s); the file's order is not the time's
  const auto errors = validateMission(m, "m.json");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(contains(errors[0], "m.json: /routes/2/start_s: /routes/2")) << errors[0];
  EXPECT_TRUE(contains(errors[0], "/routes/0 (\"table-1 alignment\") ends at 615")) << errors[0];
  // A path route's end is computed: the guidance refuses the overlap, naming both.
  m = test::demoMission();
  m.routes[1].duration_s.reset();
  m.routes[1].start_s = 600.0;
  PlanningOptions opt;
  opt.simulate = false;
  const MissionPlan p = computeMissionPlan(m, opt);
  EXPECT_TRUE(p.routes[0].computed());
  EXPECT_TRUE(p.routes[2].computed());
  EXPECT_TRUE(contains(p.routes[1].error, "/routes/0 ('table-1 alignment') and /routes/1 ('orthodromic') overlap"))
      << p.routes[1].error;
}

TEST(MissionPlan, EachRouteStandsAloneAndTheOthersAreSimulatedInOneLoop) {
  Mission m = test::demoMission();
  m.routes.push_back(offTheEarth(820.0));  // /routes/3, between routes 1 and 2
  const MissionPlan p = computeMissionPlan(m);
  ASSERT_TRUE(p.plan);
  ASSERT_EQ(p.routes.size(), 4u);
  EXPECT_FALSE(p.routes[3].computed());
  EXPECT_TRUE(contains(p.routes[3].error, "/routes/3 ('off the Earth'): ")) << p.routes[3].error;
  EXPECT_TRUE(contains(p.routes[3].error, "t = 820")) << p.routes[3].error;
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(p.routes[k].computed()) << p.routes[k].error;
  // The plan and the loop are those of the mission without the route.
  Mission without = m;
  without.routes.pop_back();
  const MissionPlan q = computeMissionPlan(without);
  ASSERT_EQ(p.plan->routes().size(), q.plan->routes().size());
  ASSERT_EQ(p.simulation.size(), p.plan->routes().size());
  std::ostringstream a, b;
  writeSimCsv(a, *p.plan, p.simulation);
  writeSimCsv(b, *q.plan, q.simulation);
  EXPECT_EQ(a.str(), b.str());
  // The route's stretches index the plan; the loop starts where the first route starts.
  EXPECT_EQ(p.plan->routes()[p.routes[1].first_stretch].route_index, 1);
  EXPECT_EQ(p.simulation.front().t0_s, p.routes[0].t0_s);
  EXPECT_EQ(p.stretchAt(p.routes[2].t0_s + 1.0), static_cast<int>(p.routes[2].first_stretch));
}

TEST(MissionPlan, ComputeListsEveryRouteWithoutAnAnswer) {
  Mission m = test::demoMission();
  m.routes.push_back(offTheEarth(1200.0));
  m.routes.insert(m.routes.begin(), offTheEarth(300.0));  // /routes/0, first in time too
  try {
    GuidancePlan::compute(m);
    FAIL() << "expected a refusal";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_TRUE(contains(msg, "/routes/0 ('off the Earth'): ")) << msg;
    EXPECT_TRUE(contains(msg, "/routes/4 ('off the Earth'): ")) << msg;
    EXPECT_EQ(std::count(msg.begin(), msg.end(), '\n'), 1) << msg;
  }
}

TEST(MissionPlan, CurvatureBeyondEq12WarnsTheActuatorsRefuse) {
  Mission m = test::demoMission();
  // A parabola 30 km right of the track bending 9 km over 50 km steps (max curvature 6.7e-6 1/m).
  // With inertia diag(0.5, 0.45, 0.1) eq 12's w_max = sqrt(M0 / 0.4) puts the limit at 6.3e-6
  // 1/m, while the torque the reference needs stays within the 1e-3 N m (measured: with the
  // demo's inertia the limit is 9.0e-6 and a 12 km bend, 9.2e-6 1/m, already needs 1.04e-3 N m:
  // there eq 12 is no more prudent than the actuators' check).
  m.spacecraft.inertia_kg_m2 = {{{0.5, 0, 0}, {0, 0.45, 0}, {0, 0, 0.1}}};
  m.disturbances.inertia_error_kg_m2 = {};
  const double b = 9e3;
  m.routes = {test::pathRoute(RouteKind::Curve, 1100.0,
                              {besideTrack(m, 1100, 30e3), besideTrack(m, 1100, 30e3 + b, 50e3),
                               besideTrack(m, 1100, 30e3 + 4 * b, 100e3), besideTrack(m, 1100, 30e3 + 9 * b, 150e3)})};
  ASSERT_TRUE(validateMission(m, "m").empty());
  PlanningOptions opt;
  opt.simulate = false;
  const MissionPlan p = computeMissionPlan(m, opt);
  ASSERT_TRUE(p.routes[0].computed()) << p.routes[0].error;
  const RouteGuidance& g = p.plan->routes().front();
  EXPECT_GT(g.max_curvature_1_m, g.curvature_limit_1_m);
  ASSERT_EQ(p.routes[0].warnings.size(), 1u);
  EXPECT_TRUE(contains(p.routes[0].warnings[0], "/routes/0: the route bends more than 000 eq 12"))
      << p.routes[0].warnings[0];
  EXPECT_EQ(p.warnings(), p.routes[0].warnings);
  // With 3 % of the torque the actuators refuse it, with the time.
  m.spacecraft.max_torque_N_m = 3e-5;
  const MissionPlan weak = computeMissionPlan(m, opt);
  EXPECT_FALSE(weak.plan);
  EXPECT_TRUE(contains(weak.routes[0].error, "/routes/0: at t = ")) << weak.routes[0].error;
  EXPECT_TRUE(contains(weak.routes[0].error, "can never follow this route")) << weak.routes[0].error;
  // A rate limit below the rate the route needs refuses it too.
  m.spacecraft.max_torque_N_m = 1e-3;
  m.spacecraft.max_rate_deg_s = 0.05;  // below the orbital rate (0.06 deg/s) any Earth pointing needs
  const MissionPlan slow = computeMissionPlan(m, opt);
  EXPECT_TRUE(contains(slow.routes[0].error, "beyond spacecraft.max_rate_deg_s = 0.05")) << slow.routes[0].error;
}

TEST(RouteStart, ADrawnRouteStartsInTheWindowOfThePassNearestWhereItWasDrawn) {
  const Mission m = test::demoMission();
  const GuidanceEnvironment env(m, 0.0, 2000.0);
  const double limit = m.spacecraft.max_off_nadir_deg;
  // Two routes drawn beside the track, at its place at 300 s and at 1000 s.
  for (double t_drawn : {300.0, 1000.0}) {
    RouteSpec r = test::pathRoute(RouteKind::Orthodromic, 0.0,
                                  {besideTrack(m, t_drawn, 100e3), besideTrack(m, t_drawn, 100e3, 200e3)});
    const auto s = bestRouteStart(m, r, r.points_deg, env, 0.0, 2000.0);
    ASSERT_TRUE(s) << t_drawn;
    EXPECT_LT(std::abs(s->t_best_s - (t_drawn + 14.0)), 40.0) << s->t_best_s;  // abeam the route
    EXPECT_GE(s->start_s, s->window.t0_s);
    EXPECT_LE(s->start_s + s->duration_s, s->window.t1_s + 1e-9);
    // 200 km at V* rho / f: tens of seconds; every point within the field of regard throughout.
    EXPECT_GT(s->duration_s, 10.0);
    for (double t = s->start_s; t <= s->start_s + s->duration_s; t += 1.0)
      EXPECT_TRUE(routeSeenAt(env, r.points_deg, 0.0, limit, t)) << t;
    // And the guidance computes it there.
    Mission one = m;
    r.start_s = std::round(s->start_s);
    one.routes = {r};
    PlanningOptions opt;
    opt.simulate = false;
    const MissionPlan p = computeMissionPlan(one, opt);
    EXPECT_TRUE(p.routes[0].computed()) << p.routes[0].error;
  }
  // A point no pass sees: no start.
  RouteSpec far = test::pathRoute(RouteKind::Orthodromic, 0.0, {besideTrack(m, 300.0, 3000e3)});
  EXPECT_FALSE(bestRouteStart(m, far, far.points_deg, env, 0.0, 2000.0));
}

}  // namespace
}  // namespace vizir
