#include "core/earth/gravity_j2.hpp"

#include <cmath>

namespace vizir {

Eigen::Vector3d GravityJ2::acceleration_m_s2(const Eigen::Vector3d& r_m) const {
  const double r2 = r_m.squaredNorm();
  const double r = std::sqrt(r2);
  const double r3 = r2 * r;
  Eigen::Vector3d a = -mu_m3_s2 / r3 * r_m;
  if (j2 != 0.0) {
    const double z = r_m.dot(pole);
    const double k = -1.5 * j2 * mu_m3_s2 * radius_m * radius_m / (r3 * r2);
    a += k * ((1.0 - 5.0 * z * z / r2) * r_m + 2.0 * z * pole);
  }
  return a;
}

}  // namespace vizir
