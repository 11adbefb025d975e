// Attitude and rate error of the actual body against the reference, seed 000 §3.1:
//   A = R_body_from_eci R_ref_from_eci^T  (reference -> body; 000: A = G F G^T, G = E here),
//   A' = -[omega_rel]x A,   omega_rel = omega - A omega_ref  (body axes),
//   S = (a23 - a32, a31 - a13, a12 - a21).
// Error rotation vector alpha: the body frame is the reference frame turned by alpha, i.e.
// A = exp(-[alpha]x) (for small angles A = E - [alpha]x, exactly 000's linearised A, and
// S = 2 sin|alpha| alpha/|alpha| ~ 2 alpha: the linear stiffness of -k_a S is 2 k_a per rad).
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vizir {

struct AttitudeError {
  Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
  Eigen::Vector3d S = Eigen::Vector3d::Zero();
  Eigen::Vector3d rotation_vector_rad = Eigen::Vector3d::Zero();  ///< alpha
  double angle_rad = 0.0;                                         ///< |alpha|
  Eigen::Vector3d w_ref_body_rad_s = Eigen::Vector3d::Zero();     ///< A omega_ref
  Eigen::Vector3d w_rel_body_rad_s = Eigen::Vector3d::Zero();     ///< omega - A omega_ref
};

inline Eigen::Vector3d sVector(const Eigen::Matrix3d& A) {
  return {A(1, 2) - A(2, 1), A(2, 0) - A(0, 2), A(0, 1) - A(1, 0)};
}

/// w_ref_ref_axes_rad_s: the reference's rate relative to ECI in reference axes.
inline AttitudeError attitudeError(const Eigen::Quaterniond& q_body_from_eci,
                                    const Eigen::Vector3d& w_body_eci_rad_s,
                                    const Eigen::Quaterniond& q_ref_from_eci,
                                    const Eigen::Vector3d& w_ref_ref_axes_rad_s) {
  AttitudeError e;
  // q_ref (x) conj(q_body) has rotation matrix A^T = exp([alpha]x): its rotation vector is alpha.
  Eigen::Quaterniond d = q_ref_from_eci * q_body_from_eci.conjugate();
  if (d.w() < 0.0) d.coeffs() = -d.coeffs();
  const double s = d.vec().norm();
  e.angle_rad = 2.0 * std::atan2(s, d.w());
  e.rotation_vector_rad = s > 1e-300 ? Eigen::Vector3d(d.vec() * (e.angle_rad / s))
                                     : Eigen::Vector3d(2.0 * d.vec());
  e.A = d.toRotationMatrix().transpose();
  e.S = sVector(e.A);
  e.w_ref_body_rad_s = e.A * w_ref_ref_axes_rad_s;
  e.w_rel_body_rad_s = w_body_eci_rad_s - e.w_ref_body_rad_s;
  return e;
}

}  // namespace vizir
