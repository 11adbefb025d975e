// Seed 002 §4.2: zero pitch, constant roll, yaw for zero transverse IMV at the centre.
// The camera is the orbital frame turned by roll beta (pitch 0), then by the yaw psi(t) that
// solves Vz(0, 0) = 0 EXACTLY with the law's own rates (the orbital frame's rotation, eq 4.3),
// not eq 3.22, which assumes a line of sight that does not turn (models.md §5.1 trap). At
// beta = 0 this is the classical yaw compensation (Orekit YawCompensation: 3.206 deg for
// a = 7178 km, i = 50 deg at the node; tests/core/guidance).
#pragma once

#include "core/guidance/attitude_law.hpp"
#include "core/guidance/guidance_environment.hpp"

namespace vizir {

class ZeroPitchLaw : public AttitudeLaw {
 public:
  ZeroPitchLaw(const GuidanceEnvironment& env, double roll_rad, double t0_s, double t1_s);
  Eigen::Quaterniond q_cam_from_ecef(double t_s) const override;
  double validFrom_s() const override { return t0_s_ - 4 * kStencilStep_s; }
  double validTo_s() const override { return t1_s_ + 4 * kStencilStep_s; }

 private:
  const GuidanceEnvironment& env_;
  double roll_rad_, t0_s_, t1_s_;
};

}  // namespace vizir
