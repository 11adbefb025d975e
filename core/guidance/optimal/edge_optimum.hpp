// The exact optimum of seed 002 eq 5.1 on the exact IMV (image_motion.hpp): residuals at the
// reference array's two edges, J = (Vx_L - V*)^2 + (Vx_R - V*)^2 + Vz_L^2 + Vz_R^2.
//  - For a fixed attitude J is quadratic in the camera rate (the IMV is affine in it): the
//    optimal rate is a 4 x 3 linear least-squares solve (normal equations). As 002 §5.2.2 says,
//    it zeroes the longitudinal residuals (exactly: they depend on (w_y, w_z) only through f and
//    z, two equations, two unknowns) and the transverse pair keeps its antisymmetric part.
//  - The yaw about the boresight is found by 1-D minimisation (localMinimum/Brent) from a first
//    guess (the analytic roots of seed_optimum.hpp).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>

#include "core/earth/ellipsoid.hpp"
#include "core/imaging/camera.hpp"

namespace vizir {

/// The camera's place and motion relative to the Earth, and the array the law serves.
struct EdgeProblem {
  const Ellipsoid* earth = nullptr;
  const Camera* camera = nullptr;
  Eigen::Vector3d r_ecef_m, v_ecef_m_s;
  int reference_array = 0;
  double height_m = 0.0;
};

struct EdgeFit {
  Eigen::Vector3d w_cam_ecef_rad_s = Eigen::Vector3d::Zero();
  ImageVelocity res_left, res_right;  ///< (Vx - V*, Vz) at z - lambda and z + lambda, m/s
  double J = 0.0;                     ///< eq 5.1, (m/s)^2
};

/// Residuals and J at the given attitude and rate; nullopt if an edge's sight misses the Earth.
std::optional<EdgeFit> edgeResiduals(const EdgeProblem& p, const Eigen::Matrix3d& R_cam_from_ecef,
                                     const Eigen::Vector3d& w_cam_ecef_rad_s);

/// The rate minimising J at the given attitude (least squares), with its residuals.
std::optional<EdgeFit> edgeOptimalRate(const EdgeProblem& p, const Eigen::Matrix3d& R_cam_from_ecef);

struct YawOptimum {
  double yaw_rad = 0.0;
  EdgeFit fit;
};

/// The local minimum of J over the yaw nearest `yaw_guess_rad`, the rate optimal at each yaw;
/// `attitude(yaw)` gives R_cam_from_ecef. Yaws whose sights miss count as J = infinity;
/// nullopt if the minimum found is such a yaw.
std::optional<YawOptimum> optimalYawNear(
    const EdgeProblem& p, const std::function<Eigen::Matrix3d(double)>& attitude,
    double yaw_guess_rad, double max_span_rad = 1.0);

}  // namespace vizir
