// Attitude kinematics of q_body_from_eci (scalar-first Hamilton, v_body = R(q) v_eci).
//
// Seed 000 eq 6 writes the kinematics for the direction-cosine matrix D (ECI -> body):
//   D' = -[omega]x D,   omega = w_body_eci in body axes.
// For the quaternion whose rotation matrix is D (q_body_from_eci) this is
//   q' = -1/2 (0, omega) (x) q,
// NOT the often quoted q' = 1/2 q (x) (0, omega): that one holds for q_eci_from_body = conj(q).
// The test quaternion_kinematics_test checks R(q)' = -[omega]x R(q) by finite differences.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vizir {

/// Time derivative of q_body_from_eci, as raw coefficients (w, x, y, z order in the returned
/// Vector4d: index 0 is the scalar part).
inline Eigen::Vector4d quaternion_rate_wxyz(const Eigen::Quaterniond& q_body_from_eci,
                                            const Eigen::Vector3d& w_body_eci_rad_s) {
  // -1/2 (0, w) (x) (q0, qv) = -1/2 ( -w.qv ,  q0 w + w x qv )
  const double q0 = q_body_from_eci.w();
  const Eigen::Vector3d qv = q_body_from_eci.vec();
  const Eigen::Vector3d& w = w_body_eci_rad_s;
  Eigen::Vector4d d;
  d(0) = 0.5 * w.dot(qv);
  d.tail<3>() = -0.5 * (q0 * w + w.cross(qv));
  return d;
}

/// Skew-symmetric cross-product matrix: skew(a) b = a x b.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}

}  // namespace vizir
