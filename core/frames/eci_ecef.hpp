// State transport between ECI (GCRF) and ECEF (ITRF, no polar motion).
//
// Positions rotate with R = R_ecef_from_eci(t) (earth_rotation.hpp). Velocities and
// accelerations take the Earth's angular velocity w = (0, 0, 7.2921158553e-5) rad/s about ITRF Z
// (doc/formats.md §1.3), the rotating-frame (Coriolis) kinematics, d/dt|inertial = d/dt|rotating + w x
// (Goldstein, Classical Mechanics, 3rd ed., §4.10):
//   r_ecef = R r_eci
//   v_ecef = R v_eci - w x r_ecef
//   a_ecef = R a_eci - 2 w x v_ecef - w x (w x r_ecef)
// and the exact inverses. The true dR/dt differs from -[w]x R by the ERA rate vs the nominal w
// (~1e-7 relative) and precession-nutation rates: ~1e-4 m/s in v for a LEO position, documented
// and measured in tests/core/frames/eci_ecef_test.cpp.
#pragma once

#include "core/frames/earth_rotation.hpp"
#include "core/frames/state.hpp"

namespace vizir {

/// The Earth's angular velocity vector in ECEF (and, numerically the same, ~in ECI) axes.
Eigen::Vector3d earthAngularVelocityEcef_rad_s();

StateEcef eciToEcef(const StateEci& s, const Eigen::Matrix3d& R_ecef_from_eci);
StateEci ecefToEci(const StateEcef& s, const Eigen::Matrix3d& R_ecef_from_eci);

StateEcef eciToEcef(const StateEci& s, const EarthRotation& earth, double t_s);
StateEci ecefToEci(const StateEcef& s, const EarthRotation& earth, double t_s);

}  // namespace vizir
