// Rigid body with a full inertia tensor and internal (wheel) angular momentum, seed 000 eq 6:
//   K' + omega x K = M_ext + M_ctrl,   K = J omega + h_w   (body axes),
// where M_ctrl = -(h_w)' is the reaction torque of the wheels on the body (for an ideal
// external torquer h_w = 0 and M_ctrl is external). Hence
//   J omega' = M_ext + M_ctrl - omega x (J omega + h_w).
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

namespace vizir {

class RigidBody {
 public:
  explicit RigidBody(const Eigen::Matrix3d& inertia_kg_m2)
      : inertia_kg_m2_(inertia_kg_m2), inertia_inv_(inertia_kg_m2.inverse()) {}

  const Eigen::Matrix3d& inertia_kg_m2() const { return inertia_kg_m2_; }
  const Eigen::Matrix3d& inertia_inverse() const { return inertia_inv_; }

  /// omega' (rad/s^2, body axes) from seed 000 eq 6.
  Eigen::Vector3d angularAcceleration(const Eigen::Vector3d& w_body_eci_rad_s,
                                       const Eigen::Vector3d& h_wheels_body_N_m_s,
                                       const Eigen::Vector3d& torque_body_N_m) const {
    const Eigen::Vector3d k = inertia_kg_m2_ * w_body_eci_rad_s + h_wheels_body_N_m_s;
    return inertia_inv_ * (torque_body_N_m - w_body_eci_rad_s.cross(k));
  }

  /// Total angular momentum in body axes, K = J omega + h_w.
  Eigen::Vector3d angularMomentumBody(const Eigen::Vector3d& w_body_eci_rad_s,
                                        const Eigen::Vector3d& h_wheels_body_N_m_s) const {
    return inertia_kg_m2_ * w_body_eci_rad_s + h_wheels_body_N_m_s;
  }

  /// Kinetic energy of the body's rotation, 1/2 (omega, J omega) (wheels excluded).
  double kinetic_energy_J(const Eigen::Vector3d& w_body_eci_rad_s) const {
    return 0.5 * w_body_eci_rad_s.dot(inertia_kg_m2_ * w_body_eci_rad_s);
  }

 private:
  Eigen::Matrix3d inertia_kg_m2_;
  Eigen::Matrix3d inertia_inv_;
};

}  // namespace vizir
