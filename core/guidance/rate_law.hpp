// A free-scan law whose rate is a function of time and attitude, w = rate(t, q) (camera axes,
// relative to ECEF): alignment (002 §4.3) and optimal (002 §5). The attitude is integrated from
// the rate by RK4 at `step_s` (001: dq/dt = -1/2 (0, w) q, normalised every step), from the
// stencil margin before the start (integrated backward) to past the end; between nodes the
// attitude is one RK4 step from the previous node (dense output of the same order).
#pragma once

#include <vector>

#include "core/guidance/attitude_law.hpp"

namespace vizir {

class RateLaw : public AttitudeLaw {
 public:
  explicit RateLaw(double step_s) : step_s_(step_s) {}
  Eigen::Quaterniond q_cam_from_ecef(double t_s) const override;
  double validFrom_s() const override { return t_first_; }
  double validTo_s() const override { return t_first_ + step_s_ * (nodes_.size() - 1); }
  /// The law's rate at (t, q); throws NoSolutionError where it has none.
  virtual Eigen::Vector3d rate(double t_s, const Eigen::Quaterniond& q_cam_from_ecef) const = 0;

 protected:
  /// Fills the nodes for a route over [t0, t1] starting from q0 at t0 (call from the derived
  /// constructor, once rate() can be evaluated).
  void buildNodes(double t0_s, double t1_s, const Eigen::Vector4d& q0);
  /// q at t1 from q0 at t0 by RK4 steps of at most step_s.
  Eigen::Vector4d integrate(double t0_s, const Eigen::Vector4d& q0, double t1_s) const;
  double step_s() const { return step_s_; }

 private:
  Eigen::Vector4d rk4Step(double t, const Eigen::Vector4d& q, double h) const;
  double step_s_;
  double t_first_ = 0.0;
  std::vector<Eigen::Vector4d> nodes_;  ///< q at t_first_ + k step_s_
};

}  // namespace vizir
