#include "core/math/quaternion_kinematics.hpp"

#include <gtest/gtest.h>

#include <random>

namespace vizir {

TEST(QuaternionKinematics, RateRoundTripAndConventionMatchesRotationMatrix) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Quaterniond q = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    const Eigen::Vector3d w(u(rng), u(rng), u(rng));
    const Eigen::Vector4d qd = quatRateFromAngularVelocity(toWxyz(q), w);
    EXPECT_LT((angularVelocityFromQuatRate(toWxyz(q), qd) - w).norm(), 1e-14);
    // dR/dt = -[w]x R for R = R_cam_from_X.
    const double h = 1e-6;
    const Eigen::Matrix3d Rp = propagateConstantRate(q, w, h).toRotationMatrix();
    const Eigen::Matrix3d Rm = propagateConstantRate(q, w, -h).toRotationMatrix();
    const Eigen::Matrix3d dR = (Rp - Rm) / (2 * h);
    EXPECT_LT((dR + skew(w) * q.toRotationMatrix()).norm(), 1e-8);
  }
}

TEST(QuaternionKinematics, AccelerationRoundTrip) {
  const Eigen::Vector4d q = toWxyz(Eigen::Quaterniond(0.3, -0.2, 0.9, 0.1).normalized());
  const Eigen::Vector3d w(0.01, -0.02, 0.005), eps(1e-4, 2e-4, -3e-5);
  const Eigen::Vector4d qd = quatRateFromAngularVelocity(q, w);
  const Eigen::Vector4d qdd = quatSecondDerivative(q, w, eps);
  EXPECT_LT((angularAccelerationFromQuat(q, qd, qdd) - eps).norm(), 1e-16);
}

TEST(QuaternionKinematics, AngleBetweenIgnoresSign) {
  const Eigen::Quaterniond a(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  Eigen::Quaterniond b = a;
  b.coeffs() *= -1;
  EXPECT_NEAR(angleBetween(a, b), 0.0, 1e-15);
  const Eigen::Quaterniond c(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(angleBetween(a, c), 0.2, 1e-14);
}

}  // namespace vizir
