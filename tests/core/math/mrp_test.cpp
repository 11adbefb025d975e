// MRP conversions, shadow sets and the kinematics of 001 eqs 3-5 against quaternion calculus.
#include "core/math/mrp.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/math/quaternion_kinematics.hpp"

namespace vizir {
namespace {

// A smooth motion Lambda(t) = q_X_from_body with Lambda' = Lambda o (0, w) / 2.
Eigen::Quaterniond motion(double t) {
  const Eigen::Vector3d axis(std::sin(0.3 * t), std::cos(0.2 * t), 0.5);
  return Eigen::Quaterniond(Eigen::AngleAxisd(0.4 + 0.25 * t, axis.normalized()));
}

Eigen::Vector3d bodyRate(double t) {
  const double h = 1e-5;
  // w = 2 vec(conj(L) o L'), L' by a central difference.
  const Eigen::Vector4d d = (toWxyz(motion(t + h)) - toWxyz(motion(t - h))) / (2 * h);
  const Eigen::Vector4d p = quatMul(quatConj(toWxyz(motion(t))), d);
  return 2.0 * p.tail<3>();
}

TEST(Mrp, RoundTripAndShadowAreTheSameAttitude) {
  for (double t = 0.0; t < 10.0; t += 0.37) {
    const Eigen::Quaterniond q = motion(t);
    const Eigen::Vector3d s = mrpFromQuaternion(q);
    EXPECT_LT(angleBetween(quaternionFromMrp(s), q), 1e-14);
    EXPECT_LT(angleBetween(quaternionFromMrp(mrpShadow(s)), q), 1e-14);
    // sigma = e tan(theta / 4) (001 eq 2): |sigma| is tan of a quarter of the rotation angle.
    const double theta = 2.0 * std::atan2(q.vec().norm(), q.w());
    EXPECT_NEAR(s.norm(), std::tan(theta / 4.0), 1e-14);
    // The shadow of the set of q is the set of -q.
    Eigen::Quaterniond minus = q;
    minus.coeffs() *= -1.0;
    EXPECT_LT((mrpFromQuaternion(minus) - mrpShadow(s)).norm(), 1e-12 * (1 + mrpShadow(s).norm()));
  }
}

TEST(Mrp, KinematicsMatchQuaternionDerivatives) {
  const double h = 1e-4;
  for (double t = 0.5; t < 9.0; t += 0.71) {
    const Eigen::Vector3d s = mrpFromQuaternion(motion(t));
    const Eigen::Vector3d sp = mrpFromQuaternion(motion(t + h)), sm = mrpFromQuaternion(motion(t - h));
    const Eigen::Vector3d sd_fd = (sp - sm) / (2 * h), sdd_fd = (sp - 2 * s + sm) / (h * h);
    const Eigen::Vector3d w = bodyRate(t);
    const Eigen::Vector3d eps = (bodyRate(t + h) - bodyRate(t - h)) / (2 * h);
    const Eigen::Vector3d sd = mrpRate(s, w);
    EXPECT_LT((sd - sd_fd).norm(), 1e-8) << t;                                         // eq 3
    EXPECT_LT((angularVelocityFromMrp(s, sd) - w).norm(), 1e-13) << t;                 // eq 3 inverse
    const Eigen::Vector3d sdd = mrpSecondDerivative(s, sd, w, eps);
    EXPECT_LT((sdd - sdd_fd).norm(), 1e-5) << t;                                       // eq 5
    EXPECT_LT((angularAccelerationFromMrp(s, sd, sdd) - eps).norm(), 1e-12) << t;      // ours
  }
}

}  // namespace
}  // namespace vizir
