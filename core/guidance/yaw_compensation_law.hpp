// Yaw compensation as a decorator (Orekit's YawCompensation over a GroundPointing law): the base
// law's boresight n is kept, and the camera is turned about it to the yaw that zeroes the
// transverse IMV at the centre of the field EXACTLY with the law's own rate (centre_yaw.hpp),
// not by 002 eq 3.22, which assumes a sight line that does not turn (doc/models.md §5.2 trap). The
// boresight's rate across itself is n x dn/dt, dn/dt by a central difference over 0.01 s of the
// base's boresight; the rate about n does not move the centre's image. The target is the base's.
#pragma once

#include <memory>

#include "core/guidance/attitude_law.hpp"
#include "core/guidance/guidance_environment.hpp"

namespace vizir {

class CentreYawCompensation : public AttitudeLaw {
 public:
  /// `pointing` must have a target (a ground-pointing law); its X axis is the yaw-zero reference.
  CentreYawCompensation(std::shared_ptr<const AttitudeLaw> pointing, const GuidanceEnvironment& env);
  Eigen::Quaterniond q_cam_from_ecef(double t_s) const override;
  double validFrom_s() const override { return pointing_->validFrom_s(); }
  double validTo_s() const override { return pointing_->validTo_s(); }
  std::optional<GroundTarget> target(double t_s) const override { return pointing_->target(t_s); }
  const AttitudeLaw& pointing() const { return *pointing_; }

 private:
  std::shared_ptr<const AttitudeLaw> pointing_;
  const GuidanceEnvironment& env_;
};

}  // namespace vizir
