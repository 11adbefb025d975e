// A camera attitude sample relative to ECEF (q_cam_from_ecef, w_cam_ecef, eps_cam_ecef: what the
// guidance tracks hold) turned into the same motion relative to ECI. With W = R_cam_from_ecef
// Omega_E (the Earth's rate in camera axes, Omega_E constant in ECEF):
//   q_cam_from_eci = q_cam_from_ecef (x) q_ecef_from_eci,
//   w_cam_eci = w_cam_ecef + W,
//   eps_cam_eci = eps_cam_ecef + d/dt W = eps_cam_ecef - w_cam_ecef x W
// (d/dt (R Omega_E) = -[w_cam_ecef]x R Omega_E, core/math/quaternion_kinematics.hpp).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/guidance/attitude_track.hpp"

namespace vizir {

struct InertialAttitude {
  Eigen::Quaterniond q_cam_from_eci = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_cam_eci_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d eps_cam_eci_rad_s2 = Eigen::Vector3d::Zero();
};

InertialAttitude inertialAttitude(const AttitudeSample& cam_from_ecef,
                                  const Eigen::Matrix3d& R_ecef_from_eci);

}  // namespace vizir
