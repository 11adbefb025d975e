#include "core/math/mrp.hpp"

namespace vizir {

Eigen::Vector3d mrpFromQuaternion(const Eigen::Quaterniond& q) {
  return q.vec() / (1.0 + q.w());
}

Eigen::Quaterniond quaternionFromMrp(const Eigen::Vector3d& sigma) {
  const double s2 = sigma.squaredNorm();
  const Eigen::Vector3d l = 2.0 * sigma / (1.0 + s2);
  return Eigen::Quaterniond((1.0 - s2) / (1.0 + s2), l.x(), l.y(), l.z());
}

Eigen::Vector3d mrpShadow(const Eigen::Vector3d& sigma) { return -sigma / sigma.squaredNorm(); }

Eigen::Vector3d mrpRate(const Eigen::Vector3d& s, const Eigen::Vector3d& w) {
  return 0.25 * (1.0 - s.squaredNorm()) * w + 0.5 * s.cross(w) + 0.5 * s * s.dot(w);
}

Eigen::Vector3d mrpSecondDerivative(const Eigen::Vector3d& s, const Eigen::Vector3d& sd,
                                    const Eigen::Vector3d& w, const Eigen::Vector3d& eps) {
  return 0.5 * (-s.dot(sd) * w + 0.5 * (1.0 - s.squaredNorm()) * eps + sd.cross(w) + s.cross(eps) +
                sd * s.dot(w) + s * sd.dot(w) + s * s.dot(eps));
}

Eigen::Vector3d angularVelocityFromMrp(const Eigen::Vector3d& s, const Eigen::Vector3d& sd) {
  const double s2 = s.squaredNorm();
  return 4.0 / ((1.0 + s2) * (1.0 + s2)) * ((1.0 - s2) * sd - 2.0 * s.cross(sd) + 2.0 * s * sd.dot(s));
}

Eigen::Vector3d angularAccelerationFromMrp(const Eigen::Vector3d& s, const Eigen::Vector3d& sd,
                                           const Eigen::Vector3d& sdd) {
  const double s2 = s.squaredNorm(), p = 1.0 + s2;
  const double g = 4.0 / (p * p), g_dot = -16.0 * s.dot(sd) / (p * p * p);
  const Eigen::Vector3d h = (1.0 - s2) * sd - 2.0 * s.cross(sd) + 2.0 * s * sd.dot(s);
  const Eigen::Vector3d h_dot =
      (1.0 - s2) * sdd - 2.0 * s.cross(sdd) + 2.0 * s * (sd.squaredNorm() + s.dot(sdd));
  return g_dot * h + g * h_dot;
}

}  // namespace vizir
