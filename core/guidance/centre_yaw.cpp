#include "core/guidance/centre_yaw.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace vizir {

Eigen::Vector3d centreYawAxis(const Eigen::Vector3d& n, const Eigen::Vector3d& a,
                              const Eigen::Vector3d& u, double depth_m,
                              const Eigen::Vector3d& w_perp) {
  const Eigen::Vector3d b = n.cross(a);
  const double num = b.dot(u) / depth_m - a.dot(w_perp);
  const double den = a.dot(u) / depth_m + b.dot(w_perp);
  const double phi = std::atan2(num, den);
  Eigen::Vector3d x = std::cos(phi) * a + std::sin(phi) * b;
  if (x.dot(u) < 0.0) x = -x;
  return x.normalized();
}

}  // namespace vizir
