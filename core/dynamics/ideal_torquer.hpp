// The actuator used when the spacecraft has no `wheels`: an ideal torquer producing the body
// torque directly, with a per-axis limit max_torque_N_m (seed 000 §4: M0 = 1e-3 N m) and the
// same dead band min_torque_N_m per axis (000 §4: 1e-7 N m). Over the limit the whole vector is
// scaled (direction kept), then each axis below min_torque is zeroed. No stored momentum.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace vizir {

struct IdealTorquer {
  double max_torque_N_m = 1e-3;
  double min_torque_N_m = 0.0;

  Eigen::Vector3d apply(const Eigen::Vector3d& commanded_N_m, bool* saturated) const {
    Eigen::Vector3d m = commanded_N_m;
    const double peak = m.cwiseAbs().maxCoeff();
    if (peak > max_torque_N_m) {
      m *= max_torque_N_m / peak;
      if (saturated) *saturated = true;
    }
    for (int i = 0; i < 3; ++i)
      if (std::abs(m(i)) < min_torque_N_m) m(i) = 0.0;
    return m;
  }
};

}  // namespace vizir
