// Law `optimal` for path-following routes (doc/formats.md §2.9; 002 eq 5.1 on a given ground path): a
// yaw decorator over a ground-pointing law. The boresight follows the route's centre line exactly
// as the RouteFollowingLaw it wraps (000 §2, the speed giving |V| = V* at the centre; its target
// is the decorator's), and the camera is turned about the boresight by the yaw
// delta(t) that minimises J of eq 5.1 at the reference array's edges, the rate being the route
// frame's (a geometric law: the path fixes the boresight's motion, the yaw is the only freedom).
// delta is computed at nodes every `step_s` (a scan of +-45 deg at the first node, then the
// local minimum next to the previous node's: continuous, no root jump) and joined by a natural
// cubic spline (C2), so q(t) = R_z(-delta(t)) q_route(t) is smooth for the differentiation
// stencils. The centre's longitudinal IMV is then V* cos(delta), its transverse V* sin(delta).
#pragma once

#include <memory>
#include <vector>

#include "core/guidance/route_following_law.hpp"
#include "core/mission/mission.hpp"

namespace vizir {

class OptimalPathLaw : public AttitudeLaw {
 public:
  /// The optimal yaw over `pointing` (any law aiming the boresight at a ground point), nodes
  /// every step_s over its validity.
  OptimalPathLaw(std::shared_ptr<const AttitudeLaw> pointing, const GuidanceEnvironment& env,
                 int reference_array, double height_m, double step_s = 0.25);
  Eigen::Quaterniond q_cam_from_ecef(double t_s) const override;
  double validFrom_s() const override { return pointing_->validFrom_s(); }
  double validTo_s() const override { return pointing_->validTo_s(); }
  /// A turn about the boresight keeps the base's target.
  std::optional<GroundTarget> target(double t_s) const override { return pointing_->target(t_s); }
  /// The yaw about the boresight relative to the base's frame, rad (positive turns +X to +Y).
  double yawAt(double t_s) const;
  const AttitudeLaw& pointing() const { return *pointing_; }

 private:
  std::shared_ptr<const AttitudeLaw> pointing_;
  double node_t0_ = 0.0, node_step_ = 0.0;
  std::vector<double> yaw_, m_;  ///< spline values and second derivatives
};

/// The law of a path-following route: the route-following pointing (whose endTime_s ends the
/// route), decorated with the optimal yaw when `kind` is optimal.
struct PathLaw {
  std::shared_ptr<const RouteFollowingLaw> pointing;
  std::shared_ptr<const AttitudeLaw> law;
};
PathLaw makePathLaw(const GuidanceEnvironment& env, const RouteCurve& curve, double t0_s,
                    double max_duration_s, double max_off_nadir_rad, LawKind kind,
                    int reference_array, double height_m);

}  // namespace vizir
