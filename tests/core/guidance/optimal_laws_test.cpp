// The `optimal` law on track routes (002 §5.3: optimal rates, yaw fixed once) and on
// orthodromic routes (route frame turned by the yaw minimising eq 5.1), through GuidancePlan.
#include <gtest/gtest.h>

#include <cmath>

#include "core/earth/constants.hpp"
#include "core/guidance/guidance_plan.hpp"
#include "core/guidance/optimal/optimal_path_law.hpp"
#include "core/guidance/optimal/optimal_program.hpp"
#include "core/guidance/optimal/optimal_track_law.hpp"
#include "core/mission/mission_json.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

Mission seedMission() {
  return loadMission(std::string(VIZIR_SOURCE_DIR) + "/tests/data/valid/seed002_fig5.json");
}

double edgeRms(const GuidanceSample& s) {
  return std::sqrt((std::pow(s.residual_left.vx_m_s, 2) + std::pow(s.residual_right.vx_m_s, 2) +
                    std::pow(s.residual_left.vz_m_s, 2) + std::pow(s.residual_right.vz_m_s, 2)) / 4);
}

TEST(OptimalTrackLaw, BeatsAlignmentAlongTheRouteAndKeepsTheLongitudinalResidualZero) {
  // Routes 0 and 1 of the seed scenario, moved to the same start: optimal vs alignment, for the
  // off-centre array.
  Mission m = seedMission();
  m.routes[1].start_s = m.routes[0].start_s;
  // The two routes overlap in time, so each is computed on its own (no slew between them).
  GuidanceOptions only0, only1;
  only0.only_route = 0;
  only1.only_route = 1;
  const auto plan0 = GuidancePlan::compute(m, only0), plan1 = GuidancePlan::compute(m, only1);
  const RouteGuidance& opt = plan0->routes()[0];
  const RouteGuidance& align = plan1->routes()[0];
  double worst_opt = 0, worst_align = 0, worst_long = 0;
  for (double t = 0.0; t <= 20.0; t += 0.5) {
    const GuidanceSample so = plan0->sample(opt, t), sa = plan1->sample(align, t);
    worst_opt = std::max(worst_opt, edgeRms(so));
    worst_align = std::max(worst_align, edgeRms(sa));
    worst_long = std::max({worst_long, std::abs(so.residual_left.vx_m_s), std::abs(so.residual_right.vx_m_s)});
  }
  std::printf("track, 20 s: worst rms edge residual optimal %.3g mm/s, alignment %.3g mm/s, "
              "optimal longitudinal %.3g mm/s\n", worst_opt * 1e3, worst_align * 1e3, worst_long * 1e3);
  EXPECT_LT(worst_opt, 0.5 * worst_align);  // measured: 0.014 vs 0.083 mm/s
  EXPECT_LT(worst_long, 1e-6);  // the track's own rate, C2-interpolated: 1 um/s
  // The start attitude has the given pitch and roll.
  const GuidanceSample s0 = plan0->sample(opt, 0.0);
  EXPECT_NEAR(s0.angles.pitch_rad * kRadToDeg, 10.0, 1e-6);
  EXPECT_NEAR(s0.angles.roll_rad * kRadToDeg, -30.0, 1e-6);
}

TEST(OptimalTrackLaw, RefusesTheGeodeticVerticalInsteadOfIgnoringIt) {
  Mission m = seedMission();
  ASSERT_EQ(m.routes[0].law, LawKind::Optimal);
  m.routes[0].vertical = VerticalKind::Geodetic;
  GuidanceOptions only0;
  only0.only_route = 0;
  try {
    GuidancePlan::compute(m, only0);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vertical 'geodetic' is not supported"), std::string::npos)
        << e.what();
  }
}

TEST(OptimalTrackLaw, LongRouteHasTheOptimalYawAtItsMiddle) {
  const Mission m = seedMission();
  const GuidanceEnvironment env(m, 0.0, 300.0);
  const RouteSpec& r = m.routes[2];
  const OptimalTrackLaw law(env, r.start_pitch_deg * kDegToRad, r.start_roll_deg * kDegToRad,
                            std::nullopt, r.reference_array, r.start_s, r.start_s + *r.duration_s);
  const double tm = law.yawFixTime_s();
  EXPECT_DOUBLE_EQ(tm, r.start_s + 40.0);
  const SpacecraftSample s = env.at(tm);
  const Eigen::Matrix3d R = law.q_cam_from_ecef(tm).toRotationMatrix();
  const ProgramAngles g =
      programAnglesFrom(s.R_orbital_from_eci * s.R_ecef_from_eci.transpose() * R.transpose());
  const EdgeProblem p{&env.ellipsoid(), &env.camera(), s.ecef.r_m, s.ecef.v_m_s, r.reference_array, 0.0};
  const auto best = optimalYawNear(
      p, [&](double psi) { return camFromEcefAtProgram(s, g.pitch_rad, g.roll_rad, psi); }, g.yaw_rad, 0.5);
  ASSERT_TRUE(best);
  EXPECT_NEAR(g.yaw_rad, best->yaw_rad, 1e-6);
  // The start keeps the given pitch and roll.
  const SpacecraftSample s0 = env.at(r.start_s);
  const ProgramAngles g0 = programAnglesFrom(s0.R_orbital_from_eci * s0.R_ecef_from_eci.transpose() *
                                             law.q_cam_from_ecef(r.start_s).toRotationMatrix().transpose());
  EXPECT_NEAR(g0.pitch_rad, r.start_pitch_deg * kDegToRad, 1e-9);
  EXPECT_NEAR(g0.roll_rad, r.start_roll_deg * kDegToRad, 1e-9);
}

TEST(OptimalPathLaw, NoWorseThanRouteFollowingAndContinuous) {
  Mission m = loadMission(std::string(VIZIR_SOURCE_DIR) + "/resources/missions/demo.json");
  m.routes = {m.routes[1]};
  m.routes[0].reference_array = 1;  // the off-centre array "b1"
  const auto rf = GuidancePlan::compute(m);
  m.routes[0].law = LawKind::Optimal;
  const auto opt = GuidancePlan::compute(m);
  const RouteGuidance& ro = opt->routes()[0];
  const RouteGuidance& rr = rf->routes()[0];
  EXPECT_NEAR(ro.t1_s, rr.t1_s, 1e-9);  // same speed along the route
  const auto* law = dynamic_cast<const OptimalPathLaw*>(ro.law.get());
  ASSERT_TRUE(law);
  double sum_o = 0, sum_r = 0, max_jump = 0, prev = law->yawAt(ro.t0_s), max_yaw = 0;
  for (double t = ro.t0_s; t <= ro.t1_s; t += 1.0) {
    sum_o += std::pow(edgeRms(opt->sample(ro, t)), 2);
    sum_r += std::pow(edgeRms(rf->sample(rr, t)), 2);
    const double y = law->yawAt(t);
    max_jump = std::max(max_jump, std::abs(y - prev));
    max_yaw = std::max(max_yaw, std::abs(y));
    prev = y;
  }
  std::printf("orthodromic: rms edge residual optimal %.4g mm/s, route_following %.4g mm/s, "
              "max |yaw| %.3g deg, max yaw change per s %.3g deg\n", std::sqrt(sum_o) * 1e3,
              std::sqrt(sum_r) * 1e3, max_yaw * kRadToDeg, max_jump * kRadToDeg);
  EXPECT_LE(sum_o, sum_r);
  EXPECT_LT(max_jump * kRadToDeg, 0.5);
}

}  // namespace
}  // namespace vizir
