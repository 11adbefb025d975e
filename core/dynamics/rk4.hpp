// Classical fourth-order Runge-Kutta step for AttitudeState, followed by the quaternion
// normalisation (the only projection: RK4 keeps |q| to O(h^5) per step, normalising removes
// the drift without touching the rate or the wheel momenta).
#pragma once

#include "core/dynamics/attitude_state.hpp"

namespace vizir {

/// deriv(t, x) -> AttitudeRate.
template <class Deriv>
AttitudeState rk4Step(const AttitudeState& x, double t_s, double h_s, Deriv&& deriv) {
  const AttitudeRate k1 = deriv(t_s, x);
  const AttitudeRate k2 = deriv(t_s + 0.5 * h_s, addScaled(x, 0.5 * h_s, k1));
  const AttitudeRate k3 = deriv(t_s + 0.5 * h_s, addScaled(x, 0.5 * h_s, k2));
  const AttitudeRate k4 = deriv(t_s + h_s, addScaled(x, h_s, k3));
  AttitudeState y;
  const double c = h_s / 6.0;
  y.q_body_from_eci_wxyz =
      x.q_body_from_eci_wxyz + c * (k1.q_body_from_eci_wxyz + 2.0 * k2.q_body_from_eci_wxyz +
                                    2.0 * k3.q_body_from_eci_wxyz + k4.q_body_from_eci_wxyz);
  y.w_body_eci_rad_s = x.w_body_eci_rad_s + c * (k1.w_body_eci_rad_s + 2.0 * k2.w_body_eci_rad_s +
                                                 2.0 * k3.w_body_eci_rad_s + k4.w_body_eci_rad_s);
  y.h_wheels_N_m_s = x.h_wheels_N_m_s + c * (k1.h_wheels_N_m_s + 2.0 * k2.h_wheels_N_m_s +
                                             2.0 * k3.h_wheels_N_m_s + k4.h_wheels_N_m_s);
  y.normalise();
  return y;
}

}  // namespace vizir
