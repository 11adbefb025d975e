// Gains of the PD (Lyapunov) law, seed 000 eq 7: scalar k_a (N m) and k_w (N m s).
// Either given (controller.k_a_N_m and k_w_N_m_s, both), or derived from controller.bandwidth_hz
// and damping for the largest principal moment J_max of the controller's inertia:
// the linearised closed loop (000 §3.2, after S = 2 alpha) is J alpha'' + k_w alpha' + 2 k_a alpha
// = 0, so w_n^2 = 2 k_a / J and 2 zeta w_n = k_w / J:
//   k_a = J_max w_n^2 / 2,   k_w = 2 zeta w_n J_max,   w_n = 2 pi bandwidth_hz.
// The other axes then have a higher natural frequency and a HIGHER damping ratio,
// zeta_i = zeta sqrt(J_max / J_ii) (with damping 0.9 the seed's smallest axis is overdamped).
// Defaults (core/mission/mission.hpp, the scenario's): kDefaultControllerBandwidth_hz and
// kDefaultControllerDamping for whichever of the two is absent.
#pragma once

#include <Eigen/Core>

#include "core/mission/mission.hpp"

namespace vizir {

struct ControllerGains {
  double k_a_N_m = 0.0;
  double k_w_N_m_s = 0.0;
};

/// Throws InputError when only one of k_a/k_w is given, when both gains and a bandwidth are
/// given, or on non-positive values.
ControllerGains controllerGains(const ControllerSpec& spec, const Eigen::Matrix3d& inertia_ctrl_kg_m2);

}  // namespace vizir
