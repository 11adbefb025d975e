#include "core/math/mrp_body.hpp"

#include "core/util/errors.hpp"

namespace vizir::mrp_body {

Eigen::Vector3d mrpFromQuat(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in.normalized();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return -q.vec() / (1.0 + q.w());  // Lambda = conj(q): lambda = -vec(q), lambda_0 = w(q)
}

Eigen::Quaterniond quatFromMrp(const Eigen::Vector3d& sigma) {
  const double s2 = sigma.squaredNorm();
  const Eigen::Vector3d lambda = 2.0 * sigma / (1.0 + s2);
  const double lambda0 = (1.0 - s2) / (1.0 + s2);
  return Eigen::Quaterniond(lambda0, -lambda.x(), -lambda.y(), -lambda.z()).normalized();
}

Eigen::Vector3d mrpShadow(const Eigen::Vector3d& sigma) {
  const double s2 = sigma.squaredNorm();
  if (!(s2 > 0.0)) throw InputError("MRP shadow set of sigma = 0 does not exist");
  return -sigma / s2;
}

Eigen::Vector3d mrpRate(const Eigen::Vector3d& s, const Eigen::Vector3d& w) {
  return 0.25 * (1.0 - s.squaredNorm()) * w + 0.5 * s.cross(w) + 0.5 * s * s.dot(w);
}

Eigen::Vector3d angularVelocityFromMrpRate(const Eigen::Vector3d& s, const Eigen::Vector3d& sd) {
  const double s2 = s.squaredNorm();
  return 4.0 / ((1.0 + s2) * (1.0 + s2)) * ((1.0 - s2) * sd - 2.0 * s.cross(sd) + 2.0 * s * sd.dot(s));
}

}  // namespace vizir::mrp_body
