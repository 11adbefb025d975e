// Seed 002 §4.3: longitudinal IMV alignment along the array, for a free scan ("track" route).
// At every instant the camera rate relative to the Earth solves the three conditions of eq 4.5
// on the exact IMV of the reference array (centre (x0, z0), half-length lambda):
//   Vz(x0, z0) = 0,   Vx(x0, z0 - lambda) = V*,   Vx(x0, z0 + lambda) = V*
// which are linear in the rate (image_motion.hpp): a 3x3 solve, exact, with eq 4.7 as the
// small-field approximation (a cross-check in the tests). The attitude follows by integrating
// dq/dt = -1/2 (0, w) q (001) with RK4 at `step_s`, normalised each step; between steps the
// attitude is one RK4 step from the previous node (dense output of the same order).
// Start: roll and pitch from the route; yaw as given, else the exact form of eq 3.22: the
// array perpendicular to the ground point's motion relative to a non-turning sight line
// (W_zp = 0, so the law's roll rate w_K = W_zp / D0 starts at zero).
#pragma once

#include <optional>

#include "core/guidance/rate_law.hpp"
#include "core/guidance/guidance_environment.hpp"
#include "core/guidance/program_angles.hpp"

namespace vizir {

/// The rate (camera axes, relative to ECEF) that meets eq 4.5 at one instant, and the residual
/// image motion it leaves (zero to rounding). Throws NoSolutionError if a sight misses.
Eigen::Vector3d alignmentRate(const GuidanceEnvironment& env, const SpacecraftSample& s,
                              const Eigen::Matrix3d& R_cam_from_ecef, int reference_array);

/// Attitude at the start of a track route: program angles relative to the orbital frame, with
/// the yaw of the exact eq 3.22 when `yaw_rad` is empty.
Eigen::Quaterniond trackStartAttitude(const GuidanceEnvironment& env, const SpacecraftSample& s,
                                      double pitch_rad, double roll_rad,
                                      std::optional<double> yaw_rad,
                                      VerticalKind vertical = VerticalKind::Geocentric);

class AlignmentLaw : public RateLaw {
 public:
  AlignmentLaw(const GuidanceEnvironment& env, const Eigen::Quaterniond& q_start_cam_from_ecef,
               int reference_array, double t0_s, double t1_s, double step_s = 0.25);
  Eigen::Vector3d rate(double t_s, const Eigen::Quaterniond& q_cam_from_ecef) const override;

 private:
  const GuidanceEnvironment& env_;
  int reference_array_;
};

}  // namespace vizir
