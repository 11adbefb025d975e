// Laws by composition, as Orekit's YawCompensationTest.testTarget: a yaw decorator turns the
// camera about the boresight of the ground-pointing law it wraps, so the target is unchanged.
// Checked both ways for each decorator: the target it reports is its base's, and its own
// boresight, intersected with the Earth independently, meets that point (to 1e-6 m).
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "core/earth/ray_ellipsoid.hpp"
#include "core/guidance/guidance_environment.hpp"
#include "core/guidance/optimal/optimal_path_law.hpp"
#include "core/guidance/roll_pointing_law.hpp"
#include "core/guidance/zero_pitch_law.hpp"
#include "core/math/angles.hpp"
#include "core/mission/mission_json.hpp"
#include "core/route/geodesic_route.hpp"

namespace vizir {
namespace {

void expectSameTarget(const AttitudeLaw& decorated, const AttitudeLaw& base, const GuidanceEnvironment& env,
                      double height_m, double t0_s, double t1_s, const char* what) {
  int checked = 0;
  double worst_turn = 0.0;
  for (double t = t0_s; t <= t1_s; t += (t1_s - t0_s) / 10.0) {
    const std::optional<GroundTarget> mine = decorated.target(t), theirs = base.target(t);
    ASSERT_TRUE(mine && theirs) << what << " t = " << t;
    EXPECT_LT((mine->point_ecef_m - theirs->point_ecef_m).norm(), 1e-6) << what << " t = " << t;
    // The decorated attitude's own boresight, cast from the spacecraft.
    const Eigen::Vector3d bore = decorated.q_cam_from_ecef(t).toRotationMatrix().row(2).transpose();
    const RayIntersection hit = intersectRay(env.ellipsoid(), env.at(t).ecef.r_m, bore, height_m);
    ASSERT_EQ(hit.hit, RayHit::Hit) << what << " t = " << t;
    EXPECT_LT((hit.point_ecef_m - theirs->point_ecef_m).norm(), 1e-6) << what << " t = " << t;
    worst_turn = std::max(worst_turn, decorated.q_cam_from_ecef(t).angularDistance(base.q_cam_from_ecef(t)));
    ++checked;
  }
  EXPECT_GE(checked, 10);
  EXPECT_GT(worst_turn, 1e-5) << what << ": the decorator must turn the camera, else the test is vacuous";
}

TEST(YawDecorator, KeepsTheTargetOfTheRouteFollowingPointing) {
  const Mission demo = loadMission(std::string(VIZIR_SOURCE_DIR) + "/resources/missions/demo.json");
  const GuidanceEnvironment env(demo, 600.0, 900.0);
  const RouteSpec& r = demo.routes[1];
  const GeodesicRoute curve(env.ellipsoid(), r.points_deg[0].lat_deg * kDegToRad, r.points_deg[0].lon_deg * kDegToRad,
                            r.points_deg[1].lat_deg * kDegToRad, r.points_deg[1].lon_deg * kDegToRad, 0.0);
  const PathLaw law = makePathLaw(env, curve, r.start_s, 40.0, 1.0, LawKind::Optimal, 1, 0.0);
  ASSERT_NE(law.law.get(), static_cast<const AttitudeLaw*>(law.pointing.get()));
  expectSameTarget(*law.law, *law.pointing, env, 0.0, r.start_s, r.start_s + 30.0, "optimal yaw");
  // The arc length travels with the target.
  EXPECT_EQ(*law.law->target(r.start_s + 10.0)->arc_length_m, law.pointing->arcLengthAt(r.start_s + 10.0));
}

TEST(YawDecorator, KeepsTheTargetOfTheRollPointing) {
  const Mission demo = loadMission(std::string(VIZIR_SOURCE_DIR) + "/resources/missions/demo.json");
  const GuidanceEnvironment env(demo, 0.0, 400.0);
  for (double roll_deg : {0.0, 25.0}) {
    const ZeroPitchLaw law(env, roll_deg * kDegToRad, 100.0, 200.0);
    expectSameTarget(law, law.pointing(), env, 0.0, 100.0, 200.0, "centre yaw");
  }
}

}  // namespace
}  // namespace vizir
