// The integrated state of the closed loop: attitude q_body_from_eci, body rate and the scalar
// momenta of up to kMaxWheels reaction wheels (fixed capacity: no heap traffic in the loop).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vizir {

constexpr int kMaxWheels = 6;
using WheelVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxWheels, 1>;
using WheelAxes = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxWheels>;

struct AttitudeState {
  Eigen::Vector4d q_body_from_eci_wxyz{1.0, 0.0, 0.0, 0.0};  ///< scalar first
  Eigen::Vector3d w_body_eci_rad_s = Eigen::Vector3d::Zero();
  WheelVector h_wheels_N_m_s;  ///< momentum of each wheel about its own axis

  Eigen::Quaterniond quaternion() const {
    const Eigen::Vector4d& c = q_body_from_eci_wxyz;
    return Eigen::Quaterniond(c(0), c(1), c(2), c(3));
  }
  void setQuaternion(const Eigen::Quaterniond& q) {
    q_body_from_eci_wxyz << q.w(), q.x(), q.y(), q.z();
  }
  void normalise() { q_body_from_eci_wxyz.normalize(); }
};

/// dx/dt for AttitudeState, same layout.
using AttitudeRate = AttitudeState;

/// x + a dx, component-wise.
inline AttitudeState addScaled(const AttitudeState& x, double a, const AttitudeRate& dx) {
  AttitudeState y;
  y.q_body_from_eci_wxyz = x.q_body_from_eci_wxyz + a * dx.q_body_from_eci_wxyz;
  y.w_body_eci_rad_s = x.w_body_eci_rad_s + a * dx.w_body_eci_rad_s;
  y.h_wheels_N_m_s = x.h_wheels_N_m_s + a * dx.h_wheels_N_m_s;
  return y;
}

}  // namespace vizir
