#include "core/math/quaternion_kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace vizir {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

Eigen::Vector4d toWxyz(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

Eigen::Quaterniond fromWxyz(const Eigen::Vector4d& wxyz) {
  return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).normalized();
}

Eigen::Vector4d quatMul(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  const Eigen::Vector3d av = a.tail<3>(), bv = b.tail<3>();
  Eigen::Vector4d r;
  r[0] = a[0] * b[0] - av.dot(bv);
  r.tail<3>() = a[0] * bv + b[0] * av + av.cross(bv);
  return r;
}

Eigen::Vector4d quatConj(const Eigen::Vector4d& q) { return {q[0], -q[1], -q[2], -q[3]}; }

namespace {
Eigen::Vector4d pure(const Eigen::Vector3d& v) { return {0.0, v.x(), v.y(), v.z()}; }
}  // namespace

Eigen::Vector4d quatRateFromAngularVelocity(const Eigen::Vector4d& q, const Eigen::Vector3d& w) {
  return -0.5 * quatMul(pure(w), q);
}

Eigen::Vector3d angularVelocityFromQuatRate(const Eigen::Vector4d& q,
                                            const Eigen::Vector4d& q_dot) {
  return (-2.0 * quatMul(q_dot, quatConj(q))).tail<3>();
}

Eigen::Vector3d angularAccelerationFromQuat(const Eigen::Vector4d& q, const Eigen::Vector4d& q_dot,
                                            const Eigen::Vector4d& q_ddot) {
  return (-2.0 * (quatMul(q_ddot, quatConj(q)) + quatMul(q_dot, quatConj(q_dot)))).tail<3>();
}

Eigen::Vector4d quatSecondDerivative(const Eigen::Vector4d& q, const Eigen::Vector3d& w,
                                     const Eigen::Vector3d& eps) {
  const Eigen::Vector4d q_dot = quatRateFromAngularVelocity(q, w);
  return -0.5 * (quatMul(pure(eps), q) + quatMul(pure(w), q_dot));
}

Eigen::Quaterniond propagateConstantRate(const Eigen::Quaterniond& q, const Eigen::Vector3d& w,
                                         double dt_s) {
  const Eigen::Vector3d phi = -w * dt_s;
  const double angle = phi.norm();
  Eigen::Quaterniond dq = Eigen::Quaterniond::Identity();
  if (angle > 0.0) dq = Eigen::Quaterniond(Eigen::AngleAxisd(angle, phi / angle));
  return (dq * q).normalized();
}

double angleBetween(const Eigen::Quaterniond& q_a, const Eigen::Quaterniond& q_b) {
  const Eigen::Quaterniond d = q_a.conjugate() * q_b;
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

}  // namespace vizir
