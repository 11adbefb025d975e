// Attitude kinematics for "q_to_from" quaternions (scalar first, Hamilton, v_to = q v_from q*).
//
// For q = q_cam_from_X and w the camera's angular velocity relative to X in camera axes,
// dR_cam_from_X/dt = -[w]x R_cam_from_X, i.e.  dq/dt = -1/2 (0, w) (x) q.
// This is 001's  Lambda' = Lambda o w / 2  written for Lambda = q* = q_X_from_cam.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vizir {

/// Cross-product matrix [v]x, so that [v]x u = v x u.
Eigen::Matrix3d skew(const Eigen::Vector3d& v);

/// Quaternion as (w, x, y, z) coefficients, and back (normalised).
Eigen::Vector4d toWxyz(const Eigen::Quaterniond& q);
Eigen::Quaterniond fromWxyz(const Eigen::Vector4d& wxyz);

/// Hamilton product on (w, x, y, z) vectors.
Eigen::Vector4d quatMul(const Eigen::Vector4d& a, const Eigen::Vector4d& b);
Eigen::Vector4d quatConj(const Eigen::Vector4d& q);

/// dq/dt of q_cam_from_X for the rate w (camera axes, relative to X).
Eigen::Vector4d quatRateFromAngularVelocity(const Eigen::Vector4d& q, const Eigen::Vector3d& w);

/// Inverse: w = -2 vec(dq/dt (x) q*) for a unit q.
Eigen::Vector3d angularVelocityFromQuatRate(const Eigen::Vector4d& q, const Eigen::Vector4d& q_dot);

/// Angular acceleration from q, dq/dt, d2q/dt2: (0, eps) = -2 (q'' q* + q' q'*).
Eigen::Vector3d angularAccelerationFromQuat(const Eigen::Vector4d& q, const Eigen::Vector4d& q_dot,
                                            const Eigen::Vector4d& q_ddot);

/// d2q/dt2 from q, w, eps (the inverse of the above): q'' = -1/2 ((0,eps) q + (0,w) q').
Eigen::Vector4d quatSecondDerivative(const Eigen::Vector4d& q, const Eigen::Vector3d& w,
                                     const Eigen::Vector3d& eps);

/// Exact propagation over dt at constant rate w: q(t + dt) = exp(-w dt / 2) (x) q(t).
Eigen::Quaterniond propagateConstantRate(const Eigen::Quaterniond& q, const Eigen::Vector3d& w,
                                         double dt_s);

/// Rotation angle of q_a* (x) q_b, rad in [0, pi].
double angleBetween(const Eigen::Quaterniond& q_a, const Eigen::Quaterniond& q_b);

}  // namespace vizir
