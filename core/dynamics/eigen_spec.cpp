#include "core/dynamics/eigen_spec.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "core/util/errors.hpp"

namespace vizir {

Eigen::Vector3d principalMoments(const Eigen::Matrix3d& inertia_kg_m2) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia_kg_m2);
  return solver.eigenvalues();
}

void validateInertia(const Eigen::Matrix3d& inertia_kg_m2, const std::string& what) {
  if (!inertia_kg_m2.allFinite()) throw InputError(what + ": inertia has non-finite entries");
  const double scale = inertia_kg_m2.cwiseAbs().maxCoeff();
  if ((inertia_kg_m2 - inertia_kg_m2.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
    throw InputError(what + ": inertia is not symmetric");
  const Eigen::Vector3d p = principalMoments(inertia_kg_m2);
  if (!(p(0) > 0.0)) throw InputError(what + ": inertia is not positive definite");
  // A rigid body's principal moments obey I1 + I2 >= I3 (equality for a flat plate).
  if (p(0) + p(1) < p(2) * (1.0 - 1e-9))
    throw InputError(what + ": principal moments violate the triangle inequality");
}

}  // namespace vizir
