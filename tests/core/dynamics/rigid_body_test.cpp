// Seed 000 eq 6: rigid body with wheel momentum; quaternion kinematics of q_body_from_eci.
#include <gtest/gtest.h>

#include <cmath>

#include "core/dynamics/attitude_state.hpp"
#include "core/math/quaternion_kinematics.hpp"
#include "core/dynamics/rigid_body.hpp"
#include "core/dynamics/rk4.hpp"

namespace vizir {
namespace {

Eigen::Matrix3d seed_inertia() {
  Eigen::Matrix3d j;
  j << 0.7, 0.002, 0.005, 0.002, 0.579, 0.009, 0.005, 0.009, 0.5;
  return j;
}

TEST(QuaternionKinematics, MatchesDirectionCosineKinematicsOfSeed000Eq6) {
  // D = R(q) must obey D' = -[w]x D (000 eq 6). Central difference of R along q' = f(q, w).
  const Eigen::Quaterniond q = Eigen::Quaterniond(0.3, -0.5, 0.6, 0.2).normalized();
  const Eigen::Vector3d w(0.02, -0.03, 0.05);
  const double dt = 1e-6;
  const Eigen::Vector4d qd = quatRateFromAngularVelocity(toWxyz(q), w);
  auto shifted = [&](double s) {
    Eigen::Quaterniond p(q.w() + s * qd(0), q.x() + s * qd(1), q.y() + s * qd(2), q.z() + s * qd(3));
    return p.normalized().toRotationMatrix();
  };
  const Eigen::Matrix3d d_dot = (shifted(dt) - shifted(-dt)) / (2.0 * dt);
  const Eigen::Matrix3d expected = -skew(w) * q.toRotationMatrix();
  EXPECT_LT((d_dot - expected).cwiseAbs().maxCoeff(), 1e-9);
  // The other convention (1/2 q (x) (0, w)) would give +D^T-side rotation: make sure we differ.
  const Eigen::Quaterniond wrong = q * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z());
  const Eigen::Vector4d wrong_rate(0.5 * wrong.w(), 0.5 * wrong.x(), 0.5 * wrong.y(), 0.5 * wrong.z());
  EXPECT_GT((wrong_rate - qd).norm(), 1e-3);
}

struct TorqueFree {
  RigidBody body;
  Eigen::Vector3d h_wheels;
  AttitudeRate operator()(double, const AttitudeState& s) const {
    AttitudeRate d;
    d.q_body_from_eci_wxyz = quatRateFromAngularVelocity(s.q_body_from_eci_wxyz, s.w_body_eci_rad_s);
    d.w_body_eci_rad_s = body.angularAcceleration(s.w_body_eci_rad_s, h_wheels, Eigen::Vector3d::Zero());
    d.h_wheels_N_m_s = WheelVector(0);
    return d;
  }
};

void check_conservation(const Eigen::Vector3d& h_wheels) {
  const TorqueFree f{RigidBody(seed_inertia()), h_wheels};
  AttitudeState x;
  x.setQuaternion(Eigen::Quaterniond(0.9, 0.1, -0.3, 0.2).normalized());
  x.w_body_eci_rad_s = Eigen::Vector3d(0.05, -0.03, 0.04);
  x.h_wheels_N_m_s = WheelVector(0);
  auto l_eci = [&](const AttitudeState& s) {
    return Eigen::Vector3d(s.quaternion().conjugate() *
                           f.body.angularMomentumBody(s.w_body_eci_rad_s, h_wheels));
  };
  const double e0 = f.body.kinetic_energy_J(x.w_body_eci_rad_s);
  const Eigen::Vector3d l0 = l_eci(x);
  const double h = 0.01;
  double max_q_dev = 0.0;
  for (int i = 0; i < 100000; ++i) {  // 1000 s
    x = rk4Step(x, i * h, h, f);
    max_q_dev = std::max(max_q_dev, std::abs(x.q_body_from_eci_wxyz.norm() - 1.0));
  }
  EXPECT_LT(std::abs(f.body.kinetic_energy_J(x.w_body_eci_rad_s) - e0) / e0, 1e-9);
  EXPECT_LT((l_eci(x) - l0).norm() / l0.norm(), 1e-9);
  EXPECT_LT(max_q_dev, 1e-14);
  // The motion is not trivial: the body rate changed direction in body axes.
  EXPECT_GT((x.w_body_eci_rad_s - Eigen::Vector3d(0.05, -0.03, 0.04)).norm(), 1e-3);
}

TEST(RigidBody, TorqueFreeConservesEnergyAndInertialMomentum) { check_conservation(Eigen::Vector3d::Zero()); }

TEST(RigidBody, TorqueFreeWithConstantWheelMomentumConservesBoth) {
  check_conservation(Eigen::Vector3d(0.01, -0.005, 0.02));
}

TEST(RigidBody, AngularAccelerationIsEq6) {
  const RigidBody b(seed_inertia());
  const Eigen::Vector3d w(0.1, 0.2, -0.1), h(0.01, 0.0, -0.02), m(1e-3, -2e-3, 5e-4);
  const Eigen::Vector3d wd = b.angularAcceleration(w, h, m);
  // K' + w x K = M with K = J w + h and h constant.
  EXPECT_LT((seed_inertia() * wd + w.cross(seed_inertia() * w + h) - m).norm(), 1e-15);
}

}  // namespace
}  // namespace vizir
