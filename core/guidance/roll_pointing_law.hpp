// A ground-pointing law for track routes: the orbital frame (local_orbital_frame.hpp) turned by
// a constant roll beta, pitch 0, yaw 0 (002 §4.2's boresight before its yaw). Its target is where
// that boresight meets the ellipsoid (core/earth/ray_ellipsoid.hpp); where it misses the Earth
// the law has no answer (NoSolutionError naming t and the roll).
#pragma once

#include "core/guidance/attitude_law.hpp"
#include "core/guidance/guidance_environment.hpp"

namespace vizir {

class RollPointingLaw : public AttitudeLaw {
 public:
  RollPointingLaw(const GuidanceEnvironment& env, double roll_rad, double t0_s, double t1_s,
                  VerticalKind vertical = VerticalKind::Geocentric);
  Eigen::Quaterniond q_cam_from_ecef(double t_s) const override;
  double validFrom_s() const override { return t0_s_ - 4 * kStencilStep_s; }
  double validTo_s() const override { return t1_s_ + 4 * kStencilStep_s; }
  std::optional<GroundTarget> target(double t_s) const override;
  Eigen::Matrix3d R_ecef_from_cam(double t_s) const override;

 private:
  const GuidanceEnvironment& env_;
  double roll_rad_, t0_s_, t1_s_;
  VerticalKind vertical_;
};

}  // namespace vizir
