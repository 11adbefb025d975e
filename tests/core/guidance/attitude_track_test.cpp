#include "core/guidance/attitude_track.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/math/quaternion_kinematics.hpp"

namespace vizir {
namespace {

// A smooth reference motion with known rate and acceleration: q(t) = exp(-phi(t)/2) q0 with a
// fixed axis and phi(t) = a t + b t^2 + c sin(t), so w = phi' n and eps = phi'' n.
struct Reference {
  Eigen::Vector3d n = Eigen::Vector3d(1, 2, -0.5).normalized();
  Eigen::Quaterniond q0 = Eigen::Quaterniond(0.9, 0.1, -0.3, 0.2).normalized();
  double phi(double t) const { return 0.01 * t + 1e-4 * t * t + 0.02 * std::sin(0.3 * t); }
  double dphi(double t) const { return 0.01 + 2e-4 * t + 0.006 * std::cos(0.3 * t); }
  double ddphi(double t) const { return 2e-4 - 0.0018 * std::sin(0.3 * t); }
  AttitudeNode node(double t) const {
    AttitudeNode k;
    k.t_s = t;
    k.q = Eigen::Quaterniond(Eigen::AngleAxisd(-phi(t), n)) * q0;
    k.w_rad_s = dphi(t) * n;
    k.eps_rad_s2 = ddphi(t) * n;
    return k;
  }
};

}  // namespace

TEST(AttitudeTrack, ReproducesASmoothMotionBetweenNodes) {
  Reference ref;
  std::vector<AttitudeNode> nodes;
  for (double t = 0; t <= 80.0; t += 0.5) nodes.push_back(ref.node(t));
  AttitudeTrack track(nodes);
  double max_angle = 0, max_w = 0, max_eps = 0;
  for (double t = 0; t <= 80.0; t += 0.013) {
    const AttitudeSample s = track.at(t);
    const AttitudeNode truth = ref.node(t);
    max_angle = std::max(max_angle, angleBetween(s.q, truth.q));
    max_w = std::max(max_w, (s.w_rad_s - truth.w_rad_s).norm());
    max_eps = std::max(max_eps, (s.eps_rad_s2 - truth.eps_rad_s2).norm());
  }
  EXPECT_LT(max_angle, 2e-11);  // measured 5e-12
  EXPECT_LT(max_w, 1e-10);  // measured 3.5e-11
  EXPECT_LT(max_eps, 2e-9);  // measured 4.9e-10
}

TEST(AttitudeTrack, RateIsTheDerivativeOfTheAttitude) {
  Reference ref;
  std::vector<AttitudeNode> nodes;
  for (double t = 0; t <= 10.0; t += 2.0) nodes.push_back(ref.node(t));
  AttitudeTrack track(nodes);
  for (double t = 0.5; t < 9.5; t += 0.37) {
    const double h = 1e-4;
    const AttitudeSample a = track.at(t - h), b = track.at(t + h), c = track.at(t);
    const Eigen::Vector4d qa = toWxyz(a.q), qb = toWxyz(b.q), qc = toWxyz(c.q);
    const Eigen::Vector3d w_num = angularVelocityFromQuatRate(qc, (qb - qa) / (2 * h));
    EXPECT_LT((w_num - c.w_rad_s).norm(), 1e-10);
    EXPECT_LT(((b.w_rad_s - a.w_rad_s) / (2 * h) - c.eps_rad_s2).norm(), 1e-8);
  }
}

TEST(AttitudeTrack, SignFlippedNodesAreMadeContinuous) {
  Reference ref;
  std::vector<AttitudeNode> nodes{ref.node(0), ref.node(1), ref.node(2)};
  nodes[1].q.coeffs() *= -1.0;
  AttitudeTrack track(nodes);
  EXPECT_LT(angleBetween(track.at(0.5).q, ref.node(0.5).q), 1e-9);
}

}  // namespace vizir
