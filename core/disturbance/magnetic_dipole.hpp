// Geomagnetic field as the IGRF-13 (2020.0) degree-1 tilted dipole, and the torque on a residual
// magnetic dipole (seed 000 names "other disturbances" in §3.2; this one is ours).
//   V = a^3 (g . r) / |r|^3,  g = (g11, h11, g10) in ECEF (T),
//   B = -grad V = (a/|r|)^3 (3 (g . u) u - g),  u = r/|r|,
// so at the north pole B = 2 g10 (a/r)^3 z (pointing down: g10 < 0). Torque M = m x B.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vizir {

constexpr double kIgrfReferenceRadius_m = 6371200.0;  ///< IGRF "a"
// IGRF-13 main-field coefficients at epoch 2020.0, degree 1 (the tilted dipole), tesla.
constexpr double kIgrf2020_g10_T = -29404.8e-9;
constexpr double kIgrf2020_g11_T = -1450.9e-9;
constexpr double kIgrf2020_h11_T = 4652.5e-9;

/// Dipole field (tesla) at an ECEF position (m), ECEF axes.
Eigen::Vector3d dipole_field_ecef_T(const Eigen::Vector3d& r_ecef_m);

inline Eigen::Vector3d magnetic_torque_N_m(const Eigen::Vector3d& dipole_body_A_m2,
                                           const Eigen::Vector3d& field_body_T) {
  return dipole_body_A_m2.cross(field_body_T);
}

}  // namespace vizir
