// Seed 000 §2: the boresight follows a route's centre line r_p(s) at the speed that gives the
// required longitudinal IMV V* at the centre, with no transverse IMV there.
//
// Reference frame (000 eq 4), in ECEF (the ground point is fixed there):
//   e1 = rho / |rho|, rho = r_p - r_sat;  e3 = e1 x tau / |e1 x tau|, tau = dr_p/ds;  e2 = e3 x e1
// Camera axes: Z = e1 (boresight), X = e2 (the scan direction: the image of the route point runs
// along +X), Y = Z x X = e3. The image of the ground point on the boresight moves at
// (f / |rho|) R_cam_from_ecef (ds/dt tau): transverse (along e3) zero by construction, and
// longitudinal V* when (000 §2, the route-parameter ODE)
//   ds/dt = V* |rho| / (f (tau . e2))
// integrated here by RK4 at `step_s`; between nodes s(t) is the cubic Hermite of s and ds/dt at
// the nodes (C1, error ~1e-10 m), cheap to sample and smooth across nodes.
// The route is refused (NoSolutionError, naming the time) where its point is beyond the
// off-nadir limit, hidden behind the limb, or seen along its own direction (tau . e2 -> 0).
#pragma once

#include <vector>

#include "core/guidance/attitude_law.hpp"
#include "core/guidance/guidance_environment.hpp"
#include "core/route/route_curve.hpp"

namespace vizir {

class RouteFollowingLaw : public AttitudeLaw {
 public:
  /// Starts at s = 0 at t0 and runs until s = length or t0 + max_duration_s, whichever first.
  RouteFollowingLaw(const GuidanceEnvironment& env, const RouteCurve& curve, double t0_s,
                    double max_duration_s, double max_off_nadir_rad, double step_s = 0.25);
  Eigen::Quaterniond q_cam_from_ecef(double t_s) const override;
  double validFrom_s() const override { return t_first_; }
  double validTo_s() const override { return t_first_ + step_s_ * (s_nodes_.size() - 1); }
  /// The route point r_p(s(t)) on the boresight, with its arc length.
  std::optional<GroundTarget> target(double t_s) const override;
  /// Time at which the route's end is imaged (or the duration cut), s.
  double endTime_s() const { return t_end_; }
  /// Route parameter (arc length) at t.
  double arcLengthAt(double t_s) const;

 private:
  double sRate(double t_s, double s_m) const;
  double rk4Step(double t, double s, double h) const;
  const GuidanceEnvironment& env_;
  const RouteCurve& curve_;
  double max_off_nadir_rad_;
  double step_s_;
  double t_first_ = 0.0;
  double t_end_ = 0.0;
  std::vector<double> s_nodes_;      ///< s at t_first_ + k step_s_
  std::vector<double> s_dot_nodes_;  ///< ds/dt there
};

}  // namespace vizir
