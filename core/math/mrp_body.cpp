#include "core/math/mrp_body.hpp"

#include "core/math/mrp.hpp"
#include "core/util/errors.hpp"

namespace vizir::mrp_body {

// The formulas live once, in core/math/mrp.hpp (001's Lambda = q_ref_from_body = conj(q)).

Eigen::Vector3d mrpFromQuat(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in.normalized();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return mrpFromQuaternion(q.conjugate());
}

Eigen::Quaterniond quatFromMrp(const Eigen::Vector3d& sigma) {
  return quaternionFromMrp(sigma).conjugate().normalized();
}

Eigen::Vector3d mrpShadow(const Eigen::Vector3d& sigma) {
  if (!(sigma.squaredNorm() > 0.0)) throw InputError("MRP shadow set of sigma = 0 does not exist");
  return vizir::mrpShadow(sigma);
}

Eigen::Vector3d mrpRate(const Eigen::Vector3d& s, const Eigen::Vector3d& w) {
  return vizir::mrpRate(s, w);
}

Eigen::Vector3d angularVelocityFromMrpRate(const Eigen::Vector3d& s, const Eigen::Vector3d& sd) {
  return angularVelocityFromMrp(s, sd);
}

}  // namespace vizir::mrp_body
