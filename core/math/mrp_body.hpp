// Modified Rodrigues parameters (MRP) of an attitude, 001 eqs 2-3 (Somova 2015).
//
// 001 writes the attitude as Lambda = q_ref_from_body (its kinematics Lambda' = Lambda o w / 2).
// We keep the project's q_body_from_ref (doc/formats.md §1.5), so Lambda = conj(q): the MRP of q is
//   sigma = lambda / (1 + lambda_0) = -vec(q) / (1 + w(q))                       (001 eq 2)
// and back  lambda = 2 sigma / (1 + s2), lambda_0 = (1 - s2) / (1 + s2), s2 = |sigma|^2.
// The rate w is the body's angular velocity relative to `ref`, in body axes (the same w as in
// quaternion_kinematics.hpp); 001 eq 3 then holds as printed (checked numerically against
// quatRateFromAngularVelocity in tests/core/math/mrp_test.cpp):
//   sigma' = 1/4 (1 - s2) w + 1/2 sigma x w + 1/2 sigma <sigma, w>
//   w = 4 / (1 + s2)^2 [(1 - s2) sigma' - 2 sigma x sigma' + 2 sigma <sigma', sigma>].
// sigma = e tan(theta / 4): |sigma| <= 1 for |theta| <= pi; the shadow set -sigma / s2 describes
// the same attitude (the other sign of q) and is used when |sigma| > 1.
// The same parameters as core/math/mrp.hpp (001 eqs 2-3), for callers holding q_body_from_ref
// (the telemetry) where mrp.hpp takes 001's Lambda = q_ref_from_body: these functions adapt the
// convention and call mrp.hpp's, where the formulas are written once.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vizir::mrp_body {

/// MRP of q_body_from_ref; the sign of q is chosen with w >= 0, so |sigma| <= 1.
Eigen::Vector3d mrpFromQuat(const Eigen::Quaterniond& q_body_from_ref);
/// q_body_from_ref of an MRP (either set), normalised, w >= 0 when |sigma| <= 1.
Eigen::Quaterniond quatFromMrp(const Eigen::Vector3d& sigma);
/// The shadow set -sigma / |sigma|^2 (same attitude). sigma = 0 has none: InputError.
Eigen::Vector3d mrpShadow(const Eigen::Vector3d& sigma);
/// 001 eq 3, direct: sigma' for the rate w (body axes, relative to ref).
Eigen::Vector3d mrpRate(const Eigen::Vector3d& sigma, const Eigen::Vector3d& w_rad_s);
/// 001 eq 3, inverse: w from sigma and sigma'.
Eigen::Vector3d angularVelocityFromMrpRate(const Eigen::Vector3d& sigma,
                                           const Eigen::Vector3d& sigma_dot);

}  // namespace vizir::mrp_body
