// An area target's points (core/opportunity/target_sight.hpp): its vertices and, along every
// edge (the closing one too), points on the edge's geodesic at most kEdgeSpacing_m apart, checked
// with GeographicLib's own distances; a point target is the point alone.
#include <gtest/gtest.h>

#include <GeographicLib/Geodesic.hpp>

#include "core/earth/constants.hpp"
#include "core/opportunity/target_sight.hpp"

namespace vizir {
namespace {

LatLonDeg geodeticOf(const Ellipsoid& e, const Eigen::Vector3d& p) {
  const Geodetic g = e.toGeodetic(p);
  return {g.lat_rad * kRadToDeg, g.lon_rad * kRadToDeg};
}

TEST(TargetSight, AnAreasEdgesAreSampledAlongTheirGeodesics) {
  const Ellipsoid e = Ellipsoid::wgs84();
  const GeographicLib::Geodesic g(e.a_m(), e.f());
  TargetSpec area;
  area.kind = TargetKind::Area;
  area.polygon_deg = {{40.0, 10.0}, {40.0, 12.0}, {41.5, 12.0}, {41.0, 10.2}};  // edges 167, 167, 160, 62 km
  const TargetSight sight(e, area);
  std::vector<LatLonDeg> pts;
  for (const Eigen::Vector3d& p : sight.points_ecef_m()) pts.push_back(geodeticOf(e, p));
  double ring_m = 0.0;
  for (size_t i = 0; i < area.polygon_deg.size(); ++i) {
    const LatLonDeg &a = area.polygon_deg[i], &b = area.polygon_deg[(i + 1) % area.polygon_deg.size()];
    double s;
    g.Inverse(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, s);
    ring_m += s;
  }
  ASSERT_GE(pts.size(), static_cast<size_t>(ring_m / TargetSight::kEdgeSpacing_m));
  // Consecutive points at most the spacing apart, the polygon's vertices among them in order,
  // and each point on its edge's geodesic (the distances through it add up).
  size_t vertex = 0;
  double along_m = 0.0;
  for (size_t i = 0; i < pts.size(); ++i) {
    const LatLonDeg& p = pts[i];
    const LatLonDeg& q = pts[(i + 1) % pts.size()];
    double s;
    g.Inverse(p.lat_deg, p.lon_deg, q.lat_deg, q.lon_deg, s);
    EXPECT_LE(s, TargetSight::kEdgeSpacing_m + 1e-3);
    along_m += s;
    const LatLonDeg& v = area.polygon_deg[vertex % area.polygon_deg.size()];
    if (std::abs(p.lat_deg - v.lat_deg) < 1e-9 && std::abs(p.lon_deg - v.lon_deg) < 1e-9) ++vertex;
  }
  EXPECT_EQ(vertex, area.polygon_deg.size());
  EXPECT_NEAR(along_m, ring_m, 1e-3);  // no point off its geodesic
  // A point target: the point.
  TargetSpec point;
  point.point_deg = {48.853, 2.349};
  EXPECT_EQ(TargetSight(e, point).points_ecef_m().size(), 1u);
}

}  // namespace
}  // namespace vizir
