// The PD (Lyapunov) attitude controller of seed 000 eq 7, with wheel momentum h_w added to the
// gyroscopic term (K = J omega + h_w, eq 6):
//   M = -M_ext_est + omega x (J omega + h_w) - J [omega_rel]x A omega_ref + J A omega_ref'
//       - k_a S - k_w omega_rel,
// with J = the controller's inertia J_ctrl = J_true - inertia_error (it does not know the error)
// and M_ext_est = the gravity-gradient torque computed with J_ctrl (switchable, default on; the
// aerodynamic and magnetic torques are not modelled on board). With a perfect model it makes
// J omega_rel' + k_w omega_rel + k_a S = 0 (000 eq 8) and
//   V = 1/2 (omega_rel, J omega_rel) + k_a (3 - tr A),   V' = -k_w |omega_rel|^2 <= 0.
// (000 writes V' with a stray factor 1/2 in front of (omega_rel, J omega_rel'): an OCR/typo; the
// derivative of the quadratic form has none. d/dt (3 - tr A) = (omega_rel, S), so the sign of
// -k_a S is the stabilising one: checked by the tests.)
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/control/attitude_error.hpp"
#include "core/control/controller_gains.hpp"
#include "core/control/reference_attitude.hpp"

namespace vizir {

struct ControlOutput {
  Eigen::Vector3d torque_body_N_m = Eigen::Vector3d::Zero();      ///< commanded, before actuators
  Eigen::Vector3d disturbance_estimate_N_m = Eigen::Vector3d::Zero();
  AttitudeError error;
  double lyapunov_J = 0.0;  ///< V with the controller's inertia
};

class PdLyapunovController {
 public:
  PdLyapunovController(const Eigen::Matrix3d& inertia_ctrl_kg_m2, const ControllerGains& gains,
                       bool gravity_gradient_estimate = true);

  ControlOutput compute(const Eigen::Quaterniond& q_body_from_eci, const Eigen::Vector3d& w_body_eci_rad_s,
                        const Eigen::Vector3d& h_wheels_body_N_m_s, const ReferenceAttitude& ref,
                        const Eigen::Vector3d& r_eci_m) const;

  const Eigen::Matrix3d& inertia_kg_m2() const { return inertia_kg_m2_; }
  const ControllerGains& gains() const { return gains_; }
  bool gravityGradientEstimate() const { return gravity_gradient_estimate_; }

 private:
  Eigen::Matrix3d inertia_kg_m2_;
  ControllerGains gains_;
  bool gravity_gradient_estimate_;
};

}  // namespace vizir
