// The reference (program) motion the controller tracks, supplied by the guidance code as a
// callback of time. Seed 000 §3.1 calls it the reference frame (ОСК) with rate omega_on.
#pragma once

#include <functional>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vizir {

struct ReferenceAttitude {
  Eigen::Quaterniond q_body_from_eci = Eigen::Quaterniond::Identity();  ///< reference "body"
  Eigen::Vector3d w_body_eci_rad_s = Eigen::Vector3d::Zero();   ///< reference axes
  Eigen::Vector3d eps_body_eci_rad_s2 = Eigen::Vector3d::Zero();  ///< d/dt of the above
};

using ReferenceAttitudeFn = std::function<ReferenceAttitude(double t_s)>;

}  // namespace vizir
