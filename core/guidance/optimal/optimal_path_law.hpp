// Law `optimal` for path-following routes (doc/formats.md §2.9; 002 eq 5.1 on a given ground path):
// the boresight follows the route's centre line exactly as RouteFollowingLaw does (000 §2, the
// speed giving |V| = V* at the centre), and the camera is turned about the boresight by the yaw
// delta(t) that minimises J of eq 5.1 at the reference array's edges, the rate being the route
// frame's (a geometric law: the path fixes the boresight's motion, the yaw is the only freedom).
// delta is computed at nodes every `step_s` (a scan of +-45 deg at the first node, then the
// local minimum next to the previous node's: continuous, no root jump) and joined by a natural
// cubic spline (C2), so q(t) = R_z(-delta(t)) q_route(t) is smooth for the differentiation
// stencils. The centre's longitudinal IMV is then V* cos(delta), its transverse V* sin(delta).
#pragma once

#include <vector>

#include "core/guidance/route_following_law.hpp"

namespace vizir {

class OptimalPathLaw : public RouteFollowingLaw {
 public:
  OptimalPathLaw(const GuidanceEnvironment& env, const RouteCurve& curve, double t0_s,
                 double max_duration_s, double max_off_nadir_rad, int reference_array,
                 double height_m, double step_s = 0.25);
  Eigen::Quaterniond q_cam_from_ecef(double t_s) const override;
  /// The yaw about the boresight relative to the route frame, rad (positive turns +X to +Y).
  double yawAt(double t_s) const;

 private:
  double node_t0_ = 0.0, node_step_ = 0.0;
  std::vector<double> yaw_, m_;  ///< spline values and second derivatives
};

}  // namespace vizir
