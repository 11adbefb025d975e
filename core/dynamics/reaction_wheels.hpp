// Reaction-wheel array (seed 000 §4 gives only the torque range of the actuators: maximum
// M0 = 1e-3 N m and a minimum realisable torque 1e-7 N m, whose dead band causes the small jumps
// of its figs 6-7). Each wheel i spins about the body axis a_i and stores the scalar momentum h_i;
// the wheels' momentum in body axes is h_w = W h, W = [a_1 ... a_n] (3 x n). The motor torque
// tau_i = h_i' (plus friction) reacts on the body: M_ctrl = -W h'.
//
// Distribution of a commanded body torque M: tau = -W^+ M with the pseudo-inverse
// W^+ = W^T (W W^T)^-1 (minimum-norm wheel torques). Then, in this order:
//   - torque limit: if max |tau_i| > max_torque, the whole vector is scaled by
//     max_torque / max|tau_i| (the body torque keeps its direction);
//   - dead band: each |tau_i| < min_torque becomes 0.
// Momentum limit (applied continuously during integration): a wheel with h_i >= h_max cannot
// gain more momentum (h_i' > 0 is cut to 0), likewise at -h_max.
// Optional viscous friction: h_i' = tau_i - c h_i (c in 1/s), a torque the controller ignores.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/dynamics/attitude_state.hpp"

namespace vizir {

struct ReactionWheelConfig {
  std::vector<Eigen::Vector3d> axes_body;  ///< normalised on construction
  double max_torque_N_m = 1e-3;
  double max_momentum_N_m_s = 0.05;
  double min_torque_N_m = 0.0;   ///< dead band per wheel
  double friction_1_s = 0.0;     ///< viscous friction coefficient (torque / momentum)
};

/// Three wheels along body X, Y, Z.
std::vector<Eigen::Vector3d> orthogonalWheelAxes();

/// Four wheels in a pyramid about body axis `symmetry_axis` (0 = X, 1 = Y, 2 = Z): each spin
/// axis makes `tilt_deg` with that axis, at azimuths 0, 90, 180, 270 deg around it (the first
/// in the plane of the symmetry axis and the next body axis, cyclically).
std::vector<Eigen::Vector3d> pyramidWheelAxes(double tilt_deg, int symmetry_axis = 2);

struct WheelCommand {
  WheelVector motor_torque_N_m;       ///< per wheel, after limit and dead band
  Eigen::Vector3d body_torque_N_m;    ///< -W tau: the body torque these motor torques make
  bool saturated = false;             ///< the torque limit scaled the command
};

class ReactionWheelArray {
 public:
  /// Throws InputError on an empty/oversized set, zero axes, axes not spanning 3-D, or
  /// non-positive limits.
  explicit ReactionWheelArray(const ReactionWheelConfig& config);

  int count() const { return static_cast<int>(axes_.cols()); }
  const WheelAxes& axes() const { return axes_; }
  const ReactionWheelConfig& config() const { return config_; }

  WheelCommand distribute(const Eigen::Vector3d& commanded_body_torque_N_m) const;

  /// h' for each wheel under motor torques `motor`, with friction and the momentum limit;
  /// sets *limited when a wheel is held at its momentum limit.
  WheelVector momentumRate(const WheelVector& motor_torque_N_m, const WheelVector& h_N_m_s,
                            bool* limited) const;

  Eigen::Vector3d bodyMomentum(const WheelVector& h_N_m_s) const { return axes_ * h_N_m_s; }
  Eigen::Vector3d bodyTorque(const WheelVector& h_rate_N_m) const { return -(axes_ * h_rate_N_m); }

 private:
  ReactionWheelConfig config_;
  WheelAxes axes_;
  Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxWheels, 3> pinv_;
};

}  // namespace vizir
