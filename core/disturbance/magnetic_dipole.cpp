#include "core/disturbance/magnetic_dipole.hpp"

#include <cmath>

namespace vizir {

Eigen::Vector3d dipole_field_ecef_T(const Eigen::Vector3d& r_ecef_m) {
  const Eigen::Vector3d g(kIgrf2020_g11_T, kIgrf2020_h11_T, kIgrf2020_g10_T);
  const double r = r_ecef_m.norm();
  const Eigen::Vector3d u = r_ecef_m / r;
  const double ar = kIgrfReferenceRadius_m / r;
  return (ar * ar * ar) * (3.0 * g.dot(u) * u - g);
}

}  // namespace vizir
