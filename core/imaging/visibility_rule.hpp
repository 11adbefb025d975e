// The one visibility rule of a ground point from the spacecraft (route following and the
// planner's windows): the line of sight must enter the surface there (sight . n < 0, n the
// outward ellipsoid normal at the point: the point is above its local horizon), and its angle
// from geocentric nadir (the off_nadir of guidance.csv) must be within the field of regard.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace vizir {

/// Angle between the unit line of sight (spacecraft -> point) and geocentric nadir (-r), rad.
inline double offNadirAngle_rad(const Eigen::Vector3d& sight_unit_ecef, const Eigen::Vector3d& r_sc_ecef_m) {
  return std::acos(std::clamp(-sight_unit_ecef.dot(r_sc_ecef_m.normalized()), -1.0, 1.0));
}

/// The line of sight enters the surface at the point (it is not behind the Earth's limb).
inline bool sightEntersSurface(const Eigen::Vector3d& sight_ecef, const Eigen::Vector3d& normal_ecef) {
  return sight_ecef.dot(normal_ecef) < 0.0;
}

}  // namespace vizir
