// Conversions from the mission's plain arrays (core/mission/mission.hpp) to Eigen, and the
// checks every physical inertia tensor must pass. Shared by dynamics, control and disturbance.
#pragma once

#include <string>

#include <Eigen/Core>

#include "core/mission/mission.hpp"

namespace vizir {

inline Eigen::Vector3d toEigen(const Vec3d& v) { return {v[0], v[1], v[2]}; }

inline Eigen::Matrix3d toEigen(const Mat3d& m) {
  Eigen::Matrix3d out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = m[i][j];
  return out;
}

/// Throws InputError (naming `what`) unless J is symmetric (to 1e-12 relative) and positive
/// definite, and satisfies the triangle inequality of principal moments (a physical body).
void validateInertia(const Eigen::Matrix3d& inertia_kg_m2, const std::string& what);

/// Principal moments, ascending (kg m^2).
Eigen::Vector3d principalMoments(const Eigen::Matrix3d& inertia_kg_m2);

}  // namespace vizir
