// How the spacecraft sees a target: the target's points in ECEF with their ellipsoid
// normals (a point target: one; an area: its polygon's vertices and points along each edge's
// geodesic at most kEdgeSpacing_m apart, so "the whole area fits" when every one of them does.
// On a sphere the vertices would do: along a great-circle arc shorter than 180 deg both the
// cosine of the central angle from the sub-satellite point and the sine of the Sun's elevation
// are sinusoids of the arc length, above a positive level on one interval shorter than half a
// turn, so an edge whose ends pass passes throughout. The edge points cover what that leaves:
// a Sun limit at or below the horizon, geodetic normals, geodesics) and its centre (from the
// vertices). At an instant:
//  - off-nadir angle of a point: the angle at the spacecraft between the geocentric nadir -r and
//    the sight P - r (guidance.csv's off_nadir_deg; the one visibility rule,
//    core/imaging/visibility_rule.hpp);
//  - above the horizon: the sight enters the surface, (P - r) . n < 0, n the ellipsoid normal at P;
//  - Sun elevation: asin(s . n), s the geocentric Sun direction (core/earth/sun.hpp, ERFA's
//    eraEpv00) in ECEF; the parallax of the Sun seen from the surface (R / 1 AU = 4e-5 rad) is
//    neglected;
//  - central angle: between r and the centre's geocentric direction, smooth through the pass and
//    least at the closest approach (the off-nadir angle grows with it on the visible side).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/earth/ellipsoid.hpp"
#include "core/guidance/guidance_environment.hpp"
#include "core/mission/mission.hpp"

namespace vizir {

class TargetSight {
 public:
  /// The largest distance between consecutive points along an area's edge.
  static constexpr double kEdgeSpacing_m = 10e3;

  TargetSight(const Ellipsoid& earth, const TargetSpec& target);

  /// The largest off-nadir angle of the target's points from the spacecraft at `sc` (deg); 180
  /// when one of them is below its horizon.
  double worstOffNadirDeg(const SpacecraftSample& sc) const;
  /// The smallest Sun elevation over the target's points (deg), the Sun's direction in ECEF.
  double lowestSunElevationDeg(const Eigen::Vector3d& sun_ecef) const;
  /// The Sun elevation at the target's centre (deg).
  double centreSunElevationDeg(const Eigen::Vector3d& sun_ecef) const;
  /// Angle between the spacecraft's radius and the centre's geocentric direction (rad).
  double centralAngle_rad(const SpacecraftSample& sc) const;

  const std::vector<Eigen::Vector3d>& points_ecef_m() const { return points_; }
  const Eigen::Vector3d& centre_ecef_m() const { return centre_; }

 private:
  std::vector<Eigen::Vector3d> points_, normals_;
  Eigen::Vector3d centre_, centre_normal_, centre_dir_;
};

/// The Sun's geocentric direction in ECEF at t (ERFA eraEpv00 in GCRF, turned by the
/// environment's Earth rotation).
Eigen::Vector3d sunDirectionEcef(const GuidanceEnvironment& env, double t_s);

}  // namespace vizir
