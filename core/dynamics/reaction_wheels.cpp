#include "core/dynamics/reaction_wheels.hpp"

#include <cmath>
#include <string>

#include <Eigen/LU>

#include "core/util/errors.hpp"

namespace vizir {

std::vector<Eigen::Vector3d> orthogonalWheelAxes() {
  return {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
}

std::vector<Eigen::Vector3d> pyramidWheelAxes(double tilt_deg, int symmetry_axis) {
  if (symmetry_axis < 0 || symmetry_axis > 2)
    throw InputError("pyramid_wheel_axes: symmetry_axis must be 0, 1 or 2");
  if (!(tilt_deg > 0.0 && tilt_deg < 90.0))
    throw InputError("pyramid_wheel_axes: tilt_deg must be in (0, 90)");
  const double tilt = tilt_deg * M_PI / 180.0;
  const Eigen::Vector3d s = Eigen::Vector3d::Unit(symmetry_axis);
  const Eigen::Vector3d u = Eigen::Vector3d::Unit((symmetry_axis + 1) % 3);
  const Eigen::Vector3d v = Eigen::Vector3d::Unit((symmetry_axis + 2) % 3);
  std::vector<Eigen::Vector3d> axes;
  for (int k = 0; k < 4; ++k) {
    const double az = k * M_PI / 2.0;
    axes.push_back(std::cos(tilt) * s + std::sin(tilt) * (std::cos(az) * u + std::sin(az) * v));
  }
  return axes;
}

ReactionWheelArray::ReactionWheelArray(const ReactionWheelConfig& config) : config_(config) {
  const int n = static_cast<int>(config.axes_body.size());
  if (n < 3 || n > kMaxWheels)
    throw InputError("spacecraft.wheels.axes: need 3 to " + std::to_string(kMaxWheels) +
                     " wheels, got " + std::to_string(n));
  if (!(config.max_torque_N_m > 0.0))
    throw InputError("spacecraft.wheels.max_torque_N_m must be positive");
  if (!(config.max_momentum_N_m_s > 0.0))
    throw InputError("spacecraft.wheels.max_momentum_N_m_s must be positive");
  if (!(config.min_torque_N_m >= 0.0) || !(config.friction_1_s >= 0.0))
    throw InputError("spacecraft: min_torque_N_m and wheel friction must be non-negative");
  axes_.resize(3, n);
  for (int i = 0; i < n; ++i) {
    const double norm = config.axes_body[i].norm();
    if (!(norm > 1e-12))
      throw InputError("spacecraft.wheels.axes/" + std::to_string(i) + ": zero axis");
    axes_.col(i) = config.axes_body[i] / norm;
    config_.axes_body[i] = axes_.col(i);
  }
  const Eigen::Matrix3d wwt = axes_ * axes_.transpose();
  Eigen::FullPivLU<Eigen::Matrix3d> lu(wwt);
  if (lu.rank() < 3 || std::abs(wwt.determinant()) < 1e-9)
    throw InputError("spacecraft.wheels.axes: the wheel axes do not span three dimensions");
  pinv_ = axes_.transpose() * wwt.inverse();
}

WheelCommand ReactionWheelArray::distribute(const Eigen::Vector3d& commanded_body_torque_N_m) const {
  WheelCommand out;
  out.motor_torque_N_m = -(pinv_ * commanded_body_torque_N_m);
  const double peak = out.motor_torque_N_m.cwiseAbs().maxCoeff();
  if (peak > config_.max_torque_N_m) {
    out.motor_torque_N_m *= config_.max_torque_N_m / peak;
    out.saturated = true;
  }
  for (int i = 0; i < count(); ++i)
    if (std::abs(out.motor_torque_N_m(i)) < config_.min_torque_N_m) out.motor_torque_N_m(i) = 0.0;
  out.body_torque_N_m = bodyTorque(out.motor_torque_N_m);
  return out;
}

WheelVector ReactionWheelArray::momentumRate(const WheelVector& motor_torque_N_m,
                                              const WheelVector& h_N_m_s, bool* limited) const {
  WheelVector rate = motor_torque_N_m - config_.friction_1_s * h_N_m_s;
  const double h_max = config_.max_momentum_N_m_s;
  for (int i = 0; i < count(); ++i) {
    if ((h_N_m_s(i) >= h_max && rate(i) > 0.0) || (h_N_m_s(i) <= -h_max && rate(i) < 0.0)) {
      rate(i) = 0.0;
      if (limited) *limited = true;
    }
  }
  return rate;
}

}  // namespace vizir
