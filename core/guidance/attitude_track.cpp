#include "core/guidance/attitude_track.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/math/hermite.hpp"
#include "core/math/quaternion_kinematics.hpp"

namespace vizir {

AttitudeTrack::AttitudeTrack(const std::vector<AttitudeNode>& nodes) : nodes_(nodes) {
  if (nodes_.size() < 2) throw std::invalid_argument("AttitudeTrack needs two nodes or more");
  for (size_t i = 1; i < nodes_.size(); ++i) {
    if (!(nodes_[i].t_s > nodes_[i - 1].t_s))
      throw std::invalid_argument("AttitudeTrack nodes must increase in time");
    if (nodes_[i].q.dot(nodes_[i - 1].q) < 0.0) nodes_[i].q.coeffs() *= -1.0;
  }
  for (const auto& n : nodes_) times_.push_back(n.t_s);
  coeffs_.reserve(nodes_.size() - 1);
  for (size_t i = 0; i + 1 < nodes_.size(); ++i) {
    const AttitudeNode& a = nodes_[i];
    const AttitudeNode& b = nodes_[i + 1];
    const double h = b.t_s - a.t_s;
    const Eigen::Vector4d p0 = toWxyz(a.q), p1 = toWxyz(b.q);
    // Derivatives in s = (t - t_i)/h: d/ds = h d/dt.
    const Eigen::Vector4d d0 = h * quatRateFromAngularVelocity(p0, a.w_rad_s);
    const Eigen::Vector4d d1 = h * quatRateFromAngularVelocity(p1, b.w_rad_s);
    const Eigen::Vector4d s0 = h * h * quatSecondDerivative(p0, a.w_rad_s, a.eps_rad_s2);
    const Eigen::Vector4d s1 = h * h * quatSecondDerivative(p1, b.w_rad_s, b.eps_rad_s2);
    // Quintic with p(0) = p0, p'(0) = d0, p''(0) = s0, p(1) = p1, p'(1) = d1, p''(1) = s1.
    const Coeffs c = quinticHermiteCoefficients<Eigen::Vector4d>(p0, d0, s0, p1, d1, s1);
    coeffs_.push_back(c);
  }
}

AttitudeSample AttitudeTrack::at(double t_s) const {
  const double t = std::clamp(t_s, times_.front(), times_.back());
  size_t i = std::upper_bound(times_.begin(), times_.end(), t) - times_.begin();
  i = std::min(std::max<size_t>(i, 1), times_.size() - 1) - 1;
  const double h = times_[i + 1] - times_[i];
  const double s = (t - times_[i]) / h;
  const Coeffs& c = coeffs_[i];
  const Eigen::Vector4d p = quinticDerivativeInU(c, s, 0);
  Eigen::Vector4d dp = quinticDerivativeInU(c, s, 1), ddp = quinticDerivativeInU(c, s, 2);
  dp /= h;
  ddp /= h * h;
  // Normalise, carrying the derivatives of p / |p| so that w and eps stay those of the attitude.
  const double n2 = p.squaredNorm(), n = std::sqrt(n2);
  const Eigen::Vector4d q = p / n;
  const double ndot = p.dot(dp) / n;
  const double nddot = (dp.squaredNorm() + p.dot(ddp)) / n - ndot * ndot / n;
  const Eigen::Vector4d q_dot = (dp - q * ndot) / n;
  const Eigen::Vector4d q_ddot = (ddp - 2.0 * q_dot * ndot - q * nddot) / n;
  AttitudeSample out;
  out.q = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  out.w_rad_s = angularVelocityFromQuatRate(q, q_dot);
  out.eps_rad_s2 = angularAccelerationFromQuat(q, q_dot, q_ddot);
  return out;
}

}  // namespace vizir
