// Seed 002 §4.2: zero pitch, constant roll, yaw for zero transverse IMV at the centre: the
// roll-pointing law (roll_pointing_law.hpp) decorated by the centre-yaw compensation
// (yaw_compensation_law.hpp). At beta = 0 with the geodetic vertical this is Orekit's
// YawCompensation of NadirPointing: 3.206 deg for a = 7178 km, i = 50 deg at the node
// (tests/core/guidance/seed_examples_test.cpp).
#pragma once

#include "core/guidance/roll_pointing_law.hpp"
#include "core/guidance/yaw_compensation_law.hpp"

namespace vizir {

class ZeroPitchLaw : public CentreYawCompensation {
 public:
  ZeroPitchLaw(const GuidanceEnvironment& env, double roll_rad, double t0_s, double t1_s,
               VerticalKind vertical = VerticalKind::Geocentric)
      : CentreYawCompensation(std::make_shared<RollPointingLaw>(env, roll_rad, t0_s, t1_s, vertical), env) {}
};

}  // namespace vizir
