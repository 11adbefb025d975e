// What the closed loop needs to know about the orbit at time t (supplied by the caller, so this
// module does not depend on the orbit/frames code).
#pragma once

#include <functional>

#include <Eigen/Core>

namespace vizir {

struct OrbitEnvironment {
  Eigen::Vector3d r_eci_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_eci_m_s = Eigen::Vector3d::Zero();  ///< inertial velocity
  Eigen::Matrix3d R_ecef_from_eci = Eigen::Matrix3d::Identity();
};

using OrbitEnvironmentFn = std::function<OrbitEnvironment(double t_s)>;

}  // namespace vizir
