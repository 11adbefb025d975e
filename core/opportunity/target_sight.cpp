#include "core/opportunity/target_sight.hpp"

#include <algorithm>
#include <cmath>

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/GeodesicLine.hpp>

#include "core/earth/constants.hpp"
#include "core/earth/sun.hpp"

namespace vizir {
namespace {

Eigen::Vector3d normalAt(const LatLonDeg& p) {
  const double lat = p.lat_deg * kDegToRad, lon = p.lon_deg * kDegToRad;
  return {std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
}

double offNadirDeg(const Eigen::Vector3d& r, const Eigen::Vector3d& p) {
  const double c = -(p - r).normalized().dot(r.normalized());
  return std::acos(std::clamp(c, -1.0, 1.0)) / kDegToRad;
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
    normals_.push_back(normalAt(p));
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const LatLonDeg& p : corners)
    sum += earth.toEcef_m({p.lat_deg * kDegToRad, p.lon_deg * kDegToRad, 0.0}).normalized();
  // The centre: the point itself, or the area's vertices' mean direction on the ellipsoid.
  const Geodetic g = earth.toGeodetic(sum.normalized() * earth.a_m());
  centre_ = earth.toEcef_m({g.lat_rad, g.lon_rad, 0.0});
  centre_normal_ = normalAt({g.lat_rad / kDegToRad, g.lon_rad / kDegToRad});
  centre_dir_ = centre_.normalized();
}

double TargetSight::worstOffNadirDeg(const SpacecraftSample& sc) const {
  const Eigen::Vector3d& r = sc.ecef.r_m;
  double worst = 0.0;
  for (size_t i = 0; i < points_.size(); ++i) {
    if ((r - points_[i]).dot(normals_[i]) <= 0.0) return 180.0;
    worst = std::max(worst, offNadirDeg(r, points_[i]));
  }
  return worst;
}

double TargetSight::lowestSunElevationDeg(const Eigen::Vector3d& sun_ecef) const {
  double lowest = 90.0;
  for (const Eigen::Vector3d& n : normals_)
    lowest = std::min(lowest, std::asin(std::clamp(sun_ecef.dot(n), -1.0, 1.0)) / kDegToRad);
  return lowest;
}

double TargetSight::centreSunElevationDeg(const Eigen::Vector3d& sun_ecef) const {
  return std::asin(std::clamp(sun_ecef.dot(centre_normal_), -1.0, 1.0)) / kDegToRad;
}

double TargetSight::centralAngle_rad(const SpacecraftSample& sc) const {
  const double c = sc.ecef.r_m.normalized().dot(centre_dir_);
  return std::acos(std::clamp(c, -1.0, 1.0));
}

Eigen::Vector3d sunDirectionEcef(const GuidanceEnvironment& env, double t_s) {
  return env.earthRotation().R_ecef_from_eci(t_s) * sunDirectionEci(env.clock().tt(t_s));
}

}  // namespace vizir
