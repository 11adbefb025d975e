#include "core/guidance/rate_law.hpp"

#include <algorithm>
#include <cmath>

#include "core/math/quaternion_kinematics.hpp"

namespace vizir {

void RateLaw::buildNodes(double t0_s, double t1_s, const Eigen::Vector4d& q0) {
  const int n_after = static_cast<int>(std::ceil((t1_s - t0_s + 4 * kStencilStep_s) / step_s_)) + 1;
  const int n_before = static_cast<int>(std::ceil(4 * kStencilStep_s / step_s_));
  t_first_ = t0_s - n_before * step_s_;
  nodes_.assign(n_before + 1, q0);
  for (int k = n_before - 1; k >= 0; --k)
    nodes_[k] = rk4Step(t_first_ + (k + 1) * step_s_, nodes_[k + 1], -step_s_);
  for (int k = 0; k < n_after; ++k)
    nodes_.push_back(rk4Step(t0_s + k * step_s_, nodes_.back(), step_s_));
}

Eigen::Vector4d RateLaw::integrate(double t0_s, const Eigen::Vector4d& q0, double t1_s) const {
  Eigen::Vector4d q = q0;
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(t1_s - t0_s) / step_s_)));
  const double h = (t1_s - t0_s) / n;
  for (int k = 0; k < n; ++k) q = rk4Step(t0_s + k * h, q, h);
  return q;
}

Eigen::Vector4d RateLaw::rk4Step(double t, const Eigen::Vector4d& q, double h) const {
  auto f = [&](double tt, const Eigen::Vector4d& qq) {
    const Eigen::Vector4d qn = qq.normalized();
    return quatRateFromAngularVelocity(qn, rate(tt, fromWxyz(qn)));
  };
  const Eigen::Vector4d k1 = f(t, q);
  const Eigen::Vector4d k2 = f(t + h / 2, q + h / 2 * k1);
  const Eigen::Vector4d k3 = f(t + h / 2, q + h / 2 * k2);
  const Eigen::Vector4d k4 = f(t + h, q + h * k3);
  return (q + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)).normalized();
}

Eigen::Quaterniond RateLaw::q_cam_from_ecef(double t_s) const {
  const double u = (t_s - t_first_) / step_s_;
  const long k = std::clamp<long>(static_cast<long>(std::floor(u)), 0, nodes_.size() - 2);
  const double tk = t_first_ + k * step_s_;
  if (t_s == tk) return fromWxyz(nodes_[k]);
  return fromWxyz(rk4Step(tk, nodes_[k], t_s - tk));
}

}  // namespace vizir
