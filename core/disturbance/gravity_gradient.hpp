// Gravity-gradient torque, seed 000 §3.2 (the torque after eq 8):
//   M_grav = 3 mu / |r|^5 (r_b x J r_b),  r_b = the spacecraft position (from the Earth's
// centre) in body axes. Zero when r_b lies along a principal axis of J.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/earth/constants.hpp"

namespace vizir {

inline Eigen::Vector3d gravity_gradient_torque_N_m(const Eigen::Matrix3d& inertia_kg_m2,
                                                   const Eigen::Vector3d& r_body_m,
                                                   double mu_m3_s2 = kEarthMu_m3_s2) {
  const double r2 = r_body_m.squaredNorm();
  const double r5 = r2 * r2 * std::sqrt(r2);
  return (3.0 * mu_m3_s2 / r5) * r_body_m.cross(inertia_kg_m2 * r_body_m);
}

}  // namespace vizir
