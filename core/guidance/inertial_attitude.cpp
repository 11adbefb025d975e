#include "core/guidance/inertial_attitude.hpp"

#include "core/frames/eci_ecef.hpp"

namespace vizir {

InertialAttitude inertialAttitude(const AttitudeSample& a, const Eigen::Matrix3d& R_ecef_from_eci) {
  InertialAttitude out;
  const Eigen::Vector3d earth_rate_cam = a.q.toRotationMatrix() * earthAngularVelocityEcef_rad_s();
  out.w_cam_eci_rad_s = a.w_rad_s + earth_rate_cam;
  out.eps_cam_eci_rad_s2 = a.eps_rad_s2 - a.w_rad_s.cross(earth_rate_cam);
  out.q_cam_from_eci = (a.q * Eigen::Quaterniond(R_ecef_from_eci)).normalized();
  return out;
}

}  // namespace vizir
