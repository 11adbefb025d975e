#include "core/control/pd_lyapunov_controller.hpp"

#include "core/disturbance/gravity_gradient.hpp"

namespace vizir {

PdLyapunovController::PdLyapunovController(const Eigen::Matrix3d& inertia_ctrl_kg_m2,
                                           const ControllerGains& gains, bool gravity_gradient_estimate)
    : inertia_kg_m2_(inertia_ctrl_kg_m2), gains_(gains), gravity_gradient_estimate_(gravity_gradient_estimate) {}

ControlOutput PdLyapunovController::compute(const Eigen::Quaterniond& q_body_from_eci,
                                            const Eigen::Vector3d& w_body_eci_rad_s,
                                            const Eigen::Vector3d& h_wheels_body_N_m_s,
                                            const ReferenceAttitude& ref, const Eigen::Vector3d& r_eci_m) const {
  ControlOutput out;
  out.error = attitudeError(q_body_from_eci, w_body_eci_rad_s, ref.q_body_from_eci, ref.w_body_eci_rad_s);
  const AttitudeError& e = out.error;
  const Eigen::Matrix3d& J = inertia_kg_m2_;
  const Eigen::Vector3d& w = w_body_eci_rad_s;
  if (gravity_gradient_estimate_)
    out.disturbance_estimate_N_m = gravity_gradient_torque_N_m(J, q_body_from_eci * r_eci_m);
  // 000 eq 7 (with h_w): every term in body axes.
  out.torque_body_N_m = -out.disturbance_estimate_N_m + w.cross(J * w + h_wheels_body_N_m_s) -
                        J * e.w_rel_body_rad_s.cross(e.w_ref_body_rad_s) +
                        J * (e.A * ref.eps_body_eci_rad_s2) - gains_.k_a_N_m * e.S -
                        gains_.k_w_N_m_s * e.w_rel_body_rad_s;
  out.lyapunov_J = 0.5 * e.w_rel_body_rad_s.dot(J * e.w_rel_body_rad_s) + gains_.k_a_N_m * (3.0 - e.A.trace());
  return out;
}

}  // namespace vizir
