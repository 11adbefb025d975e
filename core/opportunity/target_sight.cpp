#include "core/opportunity/target_sight.hpp"

#include <algorithm>
#include <cmath>

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/GeodesicLine.hpp>

#include "core/earth/constants.hpp"
#include "core/earth/ellipsoid_normal.hpp"
#include "core/earth/sun.hpp"
#include "core/imaging/visibility_rule.hpp"

namespace vizir {
namespace {

/// The Sun's elevation over the horizon of the unit normal n, deg.
double sunElevationDeg(const Eigen::Vector3d& sun_ecef, const Eigen::Vector3d& n) {
  return std::asin(std::clamp(sun_ecef.dot(n), -1.0, 1.0)) / kDegToRad;
}

/// The polygon's vertices with points along each edge's geodesic (closing edge included), at
/// most `spacing_m` apart.
std::vector<LatLonDeg> densified(const Ellipsoid& earth, const std::vector<LatLonDeg>& ring, double spacing_m) {
  const GeographicLib::Geodesic g(earth.a_m(), earth.f());
  std::vector<LatLonDeg> out;
  for (size_t i = 0; i < ring.size(); ++i) {
    const LatLonDeg& a = ring[i];
    const LatLonDeg& b = ring[(i + 1) % ring.size()];
    out.push_back(a);
    const GeographicLib::GeodesicLine line = g.InverseLine(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg);
    const int n = static_cast<int>(std::ceil(line.Distance() / spacing_m));
    for (int k = 1; k < n; ++k) {
      LatLonDeg p;
      line.Position(line.Distance() * k / n, p.lat_deg, p.lon_deg);
      out.push_back(p);
    }
  }
  return out;
}

}  // namespace

TargetSight::TargetSight(const Ellipsoid& earth, const TargetSpec& target) {
  const std::vector<LatLonDeg> corners =
      target.kind == TargetKind::Point ? std::vector<LatLonDeg>{target.point_deg} : target.polygon_deg;
  const std::vector<LatLonDeg> pts =
      target.kind == TargetKind::Point ? corners : densified(earth, corners, kEdgeSpacing_m);
  for (const LatLonDeg& p : pts) {
    points_.push_back(earth.toEcef_m({p.lat_deg * kDegToRad, p.lon_deg * kDegToRad, 0.0}));
    normals_.push_back(ellipsoidNormalEcef(p.lat_deg * kDegToRad, p.lon_deg * kDegToRad));
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const LatLonDeg& p : corners)
    sum += earth.toEcef_m({p.lat_deg * kDegToRad, p.lon_deg * kDegToRad, 0.0}).normalized();
  // The centre: the point itself, or the area's vertices' mean direction on the ellipsoid.
  const Geodetic g = earth.toGeodetic(sum.normalized() * earth.a_m());
  centre_ = earth.toEcef_m({g.lat_rad, g.lon_rad, 0.0});
  centre_normal_ = ellipsoidNormalEcef(g.lat_rad, g.lon_rad);
  centre_dir_ = centre_.normalized();
}

double TargetSight::worstOffNadirDeg(const SpacecraftSample& sc) const {
  const Eigen::Vector3d& r = sc.ecef.r_m;
  double worst = 0.0;
  for (size_t i = 0; i < points_.size(); ++i) {
    const Eigen::Vector3d sight = points_[i] - r;
    if (!sightEntersSurface(sight, normals_[i])) return 180.0;
    worst = std::max(worst, offNadirAngle_rad(sight.normalized(), r) / kDegToRad);
  }
  return worst;
}

double TargetSight::lowestSunElevationDeg(const Eigen::Vector3d& sun_ecef) const {
  double lowest = 90.0;
  for (const Eigen::Vector3d& n : normals_)
    lowest = std::min(lowest, sunElevationDeg(sun_ecef, n));
  return lowest;
}

double TargetSight::centreSunElevationDeg(const Eigen::Vector3d& sun_ecef) const {
  return sunElevationDeg(sun_ecef, centre_normal_);
}

double TargetSight::centralAngle_rad(const SpacecraftSample& sc) const {
  const double c = sc.ecef.r_m.normalized().dot(centre_dir_);
  return std::acos(std::clamp(c, -1.0, 1.0));
}

Eigen::Vector3d sunDirectionEcef(const GuidanceEnvironment& env, double t_s) {
  return env.earthRotation().R_ecef_from_eci(t_s) * sunDirectionEci(env.clock().tt(t_s));
}

}  // namespace vizir
