// The route the plan flies over a point target (core/opportunity/target_route.hpp): centred on
// the target, imaging.strip_length_km long, along the ground track (checked against the
// azimuth between two sub-satellite points a second apart), inside its window, and its verdict
// follows the smear its own guidance predicts.
#include <gtest/gtest.h>

#include <cmath>

#include <GeographicLib/Geodesic.hpp>

#include "core/mission/mission_json.hpp"
#include "core/opportunity/opportunities.hpp"

namespace vizir {
namespace {

TEST(TargetRoute, APointTargetsRouteIsCentredOnItAlongTheGroundTrackInsideItsWindow) {
  Mission m = loadMission(VIZIR_SOURCE_DIR "/resources/missions/demo.json");
  m.routes.clear();
  TargetSpec t;
  t.name = "Segou";
  t.point_deg = {12.47, -6.67};  // 30 km beside the demo's track at 6000 s
  const auto found = computeOpportunities(m, {t}, 5000.0, 7000.0);
  ASSERT_EQ(found.size(), 1u);
  const Opportunity& o = found[0];
  ASSERT_TRUE(o.route);
  ASSERT_EQ(o.route->points_deg.size(), 2u);
  const GeographicLib::Geodesic& g = GeographicLib::Geodesic::WGS84();
  double s_a, s_b, s_ab, azi_ab, azi_ba, azi_track, dummy;
  const LatLonDeg& a = o.route->points_deg[0];
  const LatLonDeg& b = o.route->points_deg[1];
  g.Inverse(t.point_deg.lat_deg, t.point_deg.lon_deg, a.lat_deg, a.lon_deg, s_a);
  g.Inverse(t.point_deg.lat_deg, t.point_deg.lon_deg, b.lat_deg, b.lon_deg, s_b);
  g.Inverse(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, s_ab, azi_ab, azi_ba);
  EXPECT_NEAR(s_a, 10e3, 1e-3);
  EXPECT_NEAR(s_b, 10e3, 1e-3);
  EXPECT_NEAR(s_ab, 20e3, 1.0);  // through the target
  // The ground track's azimuth from the sub-satellite points a second apart at the middle.
  const GuidanceEnvironment env(m, 5000.0, 7000.0);
  const double tm = 0.5 * (o.window.t0_s + o.window.t1_s);
  const Geodetic p0 = env.ellipsoid().toGeodetic(env.at(tm - 1.0).ecef.r_m);
  const Geodetic p1 = env.ellipsoid().toGeodetic(env.at(tm + 1.0).ecef.r_m);
  g.Inverse(p0.lat_rad * 180.0 / M_PI, p0.lon_rad * 180.0 / M_PI, p1.lat_rad * 180.0 / M_PI,
            p1.lon_rad * 180.0 / M_PI, dummy, azi_track, azi_ba);
  EXPECT_NEAR(azi_ab, azi_track, 1.0);
  // Imaged inside the window, around its middle, with its guidance's verdict.
  EXPECT_GE(o.quality.t0_s, o.window.t0_s);
  EXPECT_LE(o.quality.t1_s, o.window.t1_s);
  EXPECT_NEAR(0.5 * (o.quality.t0_s + o.quality.t1_s), tm, 0.5);
  ASSERT_TRUE(o.quality.smear_px);
  EXPECT_EQ(o.quality.verdict, *o.quality.smear_px <= 0.5 ? OpportunityVerdict::Ok : OpportunityVerdict::SmearOver);
  EXPECT_LT(*o.quality.smear_px, 0.5);  // 3 deg off nadir
}

}  // namespace
}  // namespace vizir
