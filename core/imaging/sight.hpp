// From a focal-plane point to the ground point it sees, and that point's image motion.
// The ray is intersected exactly with the ellipsoid raised by the route height (000 eqs 10-11,
// core/earth/ray_ellipsoid.hpp); a ray that misses or grazes the Earth has no ground point.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "core/earth/ray_ellipsoid.hpp"
#include "core/imaging/image_motion.hpp"

namespace vizir {

/// The camera's pose and motion relative to the Earth at one instant.
struct CameraPose {
  Eigen::Vector3d r_ecef_m;               ///< camera (spacecraft) position
  Eigen::Vector3d v_ecef_m_s;             ///< its velocity relative to the Earth
  Eigen::Matrix3d R_cam_from_ecef;
  Eigen::Vector3d w_cam_ecef_rad_s = Eigen::Vector3d::Zero();  ///< rate relative to ECEF, cam axes
};

struct GroundSight {
  Eigen::Vector3d point_ecef_m;
  Eigen::Vector3d p_cam_m;  ///< camera -> point, camera axes (p_cam_m.z() is the depth)
  double range_m = 0.0;
};

/// The ground point seen at `fp`, or nullopt when the ray misses or grazes the Earth.
std::optional<GroundSight> sightAt(const Ellipsoid& earth, const CameraPose& pose,
                                   const FocalPoint& fp, double focal_length_m, double height_m);

/// IMV of a ground point as an affine function of the camera rate (pose.w is not used).
ImageVelocityLinear imvLinear(const CameraPose& pose, const GroundSight& sight,
                              double focal_length_m);

/// IMV at `fp` with the pose's rate, or nullopt when the ray misses the Earth.
std::optional<ImageVelocity> imvAt(const Ellipsoid& earth, const CameraPose& pose,
                                   const FocalPoint& fp, double focal_length_m, double height_m);

}  // namespace vizir
