// The orbital frame O X_o Y_o Z_o of 002 §2.1.4 (doc/models.md §1.3), its TRIAD construction (001).
//
// 002 §2.1.4: Y_o along the spacecraft's radius vector, X_o in the orbit plane toward the motion,
// Z_o completing a right-handed frame. With h = r x v:
//   Y_o = r / |r|,  X_o = (h x r) / |h x r|,  Z_o = X_o x Y_o = -h / |h|
// so Z_o is the NEGATIVE orbit normal (X forward, Y up, right-handed).
//
// Input frame: the functions accept r, v in any frame F and return rows expressed in F.
//  - F = ECI with the inertial velocity: the orbital frame of 002 (plane of the inertial orbit).
//  - F = ECEF with the Earth-relative velocity: a "ground-track" orbital frame; its X_o leans
//    from the ECI one by about (w_E R cos i)/v ~ 3.5 deg near the equator. Not the same frame:
//    pass the ECI pair unless you mean the ground-relative one.
// Degenerate input (|r| = 0 or r parallel to v) throws InputError.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vizir {

/// Rows are X_o, Y_o, Z_o in the input frame F, so v_orbital = R * v_F ("R_orbital_from_F").
Eigen::Matrix3d R_orbital_from_frame(const Eigen::Vector3d& r_m, const Eigen::Vector3d& v_m_s);

/// The same rotation as a unit quaternion q_orbital_from_F (scalar first, w >= 0), built by the
/// TRIAD algorithm (Black 1964; Shuster & Oh 1981) from the two observation pairs
/// (r-hat -> Y_o, exact) and (h-hat -> -Z_o), which is how 001 (§ animation) derives the orbital
/// frame from the GNSS r, v. Equals the quaternion of R_orbital_from_frame to rounding.
Eigen::Quaterniond q_orbital_from_frame_triad(const Eigen::Vector3d& r_m,
                                              const Eigen::Vector3d& v_m_s);

}  // namespace vizir
