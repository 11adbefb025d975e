// Aerodynamic torque, seed 000 §3.2 (after eq 8):
//   M_atm = -rho Cx S v^2 r_a (e_a x e_v) / 2 = r_cp x F,  F = -1/2 rho Cx S |v| v,
// with v the velocity of the centre of mass relative to the atmosphere (co-rotating with the
// Earth: v_rel = v_eci - Omega_E x r), r_cp = r_a e_a the centre of pressure from the centre of
// mass, all in body axes. A constant projected area S (no attitude dependence), as in the seed.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vizir {

struct AerodynamicConfig {
  double area_m2 = 0.1;
  double cd = 2.2;
  Eigen::Vector3d cp_offset_body_m{0.05, 0.0, 0.0};
};

/// The defaults used when the scenario gives no `spacecraft.drag`: seed 000 §4 gives no
/// aerodynamic data for TabletSat-Aurora, so these are documented assumptions of ours:
/// S = 0.1 m^2, Cd = 2.2, centre of pressure 5 cm ahead of the centre of mass along body X.
inline AerodynamicConfig defaultAerodynamicConfig() { return AerodynamicConfig{}; }

inline Eigen::Vector3d aerodynamic_force_N(const AerodynamicConfig& c, double density_kg_m3,
                                           const Eigen::Vector3d& v_rel_body_m_s) {
  return (-0.5 * density_kg_m3 * c.cd * c.area_m2 * v_rel_body_m_s.norm()) * v_rel_body_m_s;
}

inline Eigen::Vector3d aerodynamic_torque_N_m(const AerodynamicConfig& c, double density_kg_m3,
                                              const Eigen::Vector3d& v_rel_body_m_s) {
  return c.cp_offset_body_m.cross(aerodynamic_force_N(c, density_kg_m3, v_rel_body_m_s));
}

}  // namespace vizir
