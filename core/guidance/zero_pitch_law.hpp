// Seed 002 §4.2: zero pitch, constant roll, yaw for zero transverse IMV at the centre.
// The camera is the orbital frame (local_orbital_frame.hpp) turned by roll beta, pitch 0, then
// by the yaw psi(t) that solves Vz(0, 0) = 0 EXACTLY with the law's own rate, not eq 3.22,
// which assumes a sight line that does not turn (doc/models.md §5.2 trap). The rate of the
// boresight n(t) across itself is n x dn/dt (a central difference over 0.01 s); the rate about
// n does not move the centre's image (centre_yaw.hpp). At beta = 0 with the geodetic vertical
// this is Orekit's YawCompensation of NadirPointing: 3.206 deg for a = 7178 km, i = 50 deg at
// the node (tests/core/guidance/seed_examples_test.cpp).
#pragma once

#include "core/guidance/attitude_law.hpp"
#include "core/guidance/guidance_environment.hpp"

namespace vizir {

class ZeroPitchLaw : public AttitudeLaw {
 public:
  ZeroPitchLaw(const GuidanceEnvironment& env, double roll_rad, double t0_s, double t1_s,
               VerticalKind vertical = VerticalKind::Geocentric);
  Eigen::Quaterniond q_cam_from_ecef(double t_s) const override;
  double validFrom_s() const override { return t0_s_ - 4 * kStencilStep_s; }
  double validTo_s() const override { return t1_s_ + 4 * kStencilStep_s; }

 private:
  /// Boresight and the yaw-zero X axis in ECEF at t.
  std::pair<Eigen::Vector3d, Eigen::Vector3d> axesAt(const SpacecraftSample& s) const;
  const GuidanceEnvironment& env_;
  double roll_rad_, t0_s_, t1_s_;
  VerticalKind vertical_;
};

}  // namespace vizir
