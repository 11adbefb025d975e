// Modified Rodrigues parameters (001 eqs 2-5): sigma = e tan(theta/4) of a quaternion
// Lambda = (l0, l) with 001's kinematics Lambda' = Lambda o omega / 2, i.e. Lambda = q_X_from_body
// (the conjugate of our q_body_from_X) and omega the body's rate relative to X in body axes.
//
//   (2) sigma = l / (1 + l0);  l = 2 sigma / (1 + s2),  l0 = (1 - s2) / (1 + s2),  s2 = |sigma|^2
//   (3) sigma' = 1/4 (1 - s2) w + 1/2 sigma x w + 1/2 sigma <sigma, w>
//       w = 4 / (1 + s2)^2 [(1 - s2) sigma' - 2 sigma x sigma' + 2 sigma <sigma', sigma>]
//   (5) sigma'' = 1/2 [-<sigma, sigma'> w + 1/2 (1 - s2) eps + sigma' x w + sigma x eps
//                 + sigma' <sigma, w> + sigma <sigma', w> + sigma <sigma, eps>]
// and, differentiating the inverse of (3) (ours): eps = g' h + g h' with g = 4 / (1 + s2)^2,
// h the bracket, g' = -16 <sigma, sigma'> / (1 + s2)^3,
// h' = (1 - s2) sigma'' - 2 sigma x sigma'' + 2 sigma (|sigma'|^2 + <sigma, sigma''>).
// All verified against quaternion finite differences in tests/core/math/mrp_test.cpp.
// -q gives the shadow set -sigma / |sigma|^2: the same attitude, |sigma| <= 1 when l0 >= 0.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vizir {

Eigen::Vector3d mrpFromQuaternion(const Eigen::Quaterniond& lambda);
Eigen::Quaterniond quaternionFromMrp(const Eigen::Vector3d& sigma);
/// The shadow set -sigma / |sigma|^2 (same attitude).
Eigen::Vector3d mrpShadow(const Eigen::Vector3d& sigma);

Eigen::Vector3d mrpRate(const Eigen::Vector3d& sigma, const Eigen::Vector3d& w);
Eigen::Vector3d mrpSecondDerivative(const Eigen::Vector3d& sigma, const Eigen::Vector3d& sigma_dot,
                                    const Eigen::Vector3d& w, const Eigen::Vector3d& eps);
Eigen::Vector3d angularVelocityFromMrp(const Eigen::Vector3d& sigma,
                                       const Eigen::Vector3d& sigma_dot);
Eigen::Vector3d angularAccelerationFromMrp(const Eigen::Vector3d& sigma,
                                           const Eigen::Vector3d& sigma_dot,
                                           const Eigen::Vector3d& sigma_ddot);

}  // namespace vizir
