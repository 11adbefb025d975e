// Seed 002 §5 for a free scan ("track" route, law `optimal`): at every instant the camera rate
// is the exact optimum of eq 5.1 at the current attitude (edge_optimum.hpp, the exact form of
// eqs 5.7-5.10), and the attitude is integrated from it (rate_law.hpp, as AlignmentLaw).
// The yaw is chosen once (002 §5.3): optimal at the start for routes up to `short_route_s`
// (10 s: the residual of a yaw fixed at one instant grows about linearly away from it, by up to
// 0.01 mm/s per s in the seed's setting), else optimal at the middle of the route, the initial yaw then found by integrating to the
// middle and correcting the start yaw until the yaw there is the optimum (a shooting form of
// the seed's backward integration that keeps the given start pitch and roll). A given
// start_yaw_deg overrides the choice.
#pragma once

#include <optional>
#include <vector>

#include "core/guidance/rate_law.hpp"
#include "core/guidance/guidance_environment.hpp"

namespace vizir {

constexpr double kShortRoute_s = 10.0;

class OptimalTrackLaw : public RateLaw {
 public:
  OptimalTrackLaw(const GuidanceEnvironment& env, double pitch_rad, double roll_rad,
                  std::optional<double> yaw_rad, int reference_array, double t0_s, double t1_s,
                  double step_s = 0.25, double short_route_s = kShortRoute_s);
  /// The exact optimal rate at (t, q); throws NoSolutionError if an edge's sight misses.
  Eigen::Vector3d rate(double t_s, const Eigen::Quaterniond& q_cam_from_ecef) const override;
  /// Time at which the yaw was made optimal (start or middle) and the start yaw (program psi).
  double yawFixTime_s() const { return t_fix_; }
  double startYaw_rad() const { return start_yaw_; }

 private:
  const GuidanceEnvironment& env_;
  int reference_array_;
  double t_fix_ = 0.0;
  double start_yaw_ = 0.0;
};

}  // namespace vizir
