// Program angles of seed 002 (§3.1, eqs 3.1-3.2): pitch alpha, roll beta, yaw psi of the camera
// relative to the orbital frame (Y_o up along r, X_o forward in the orbit plane, Z_o = X_o x Y_o).
//
// A^T = A_psi A_beta A_alpha, A (program -> orbital) given element by element in eq 3.2:
//   a11 = ca cp - sa sb sp   a12 = -sa cb   a13 = ca sp + sa sb cp
//   a21 = sa cp + ca sb sp   a22 =  ca cb   a23 = sa sp - ca sb cp
//   a31 = -cb sp             a32 =  sb      a33 = cb cp
// The seed's program axes are x (columns), y (optical axis, pointing away from the scene) and z
// (rows); ours (doc/formats.md §1.3) are X = x, Y = z, Z = -y (boresight toward the scene), so
// R_orbital_from_cam = A M with M mapping camera to seed coordinates, (X, Y, Z) -> (X, -Z, Y).
// At zero angles the boresight is -Y_o (geocentric nadir) and +X along the flight.
#pragma once

#include <Eigen/Core>

namespace vizir {

struct ProgramAngles {
  double pitch_rad = 0.0;  ///< alpha: boresight tilted forward (+X_o) for alpha > 0
  double roll_rad = 0.0;   ///< beta: boresight tilted toward -Z_o = the orbit normal r x v,
                           ///< i.e. to the left of the flight, for beta > 0 (002 §4.2, fig 1.7)
  double yaw_rad = 0.0;    ///< psi: rotation about the optical axis y (= -Z)
};

/// The seed's matrix A (program -> orbital), eq 3.2.
Eigen::Matrix3d seedProgramMatrix(const ProgramAngles& angles);

/// Camera axes in orbital axes: v_orbital = R v_cam.
Eigen::Matrix3d R_orbital_from_cam(const ProgramAngles& angles);

/// Inverse of R_orbital_from_cam: beta in [-90, 90] deg, alpha and psi in (-180, 180].
ProgramAngles programAnglesFrom(const Eigen::Matrix3d& R_orbital_from_cam);

}  // namespace vizir
