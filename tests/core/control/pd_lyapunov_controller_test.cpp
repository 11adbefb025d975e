// core/control/pd_lyapunov_controller (000 eq 7): on the reference the command is the
// feed-forward alone (gyroscopic term + J eps_ref, checked against Euler's equation written
// here); small errors give the restoring torques -2 k_a alpha and -k_w w_rel (the signs that
// stabilise); and the closed loop, integrated here with the controller evaluated at every RK4
// stage (perfect model, no disturbance), tracks an accelerating reference with
// V' = -k_w |w_rel|^2 <= 0 (000 eq 8) and converges.
#include <gtest/gtest.h>

#include <cmath>

#include "core/control/pd_lyapunov_controller.hpp"
#include "core/disturbance/gravity_gradient.hpp"

namespace vizir {
namespace {

Eigen::Matrix3d inertia() {
  Eigen::Matrix3d J;
  J << 0.7, 0.02, -0.01, 0.02, 0.6, 0.03, -0.01, 0.03, 0.5;
  return J;
}
const ControllerGains kGains{0.05, 0.3};
const Eigen::Vector3d kAxis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();

// Reference turning about a fixed axis with rate w0 + e t (reference axes): for q = q_ref_from_eci,
// dq/dt = -1/2 (0, w) q, so q(t) = rot(-(w0 t + e t^2 / 2), n) q0.
ReferenceAttitude reference(double t) {
  const double w0 = 0.01, e = 2e-4;
  ReferenceAttitude r;
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()));
  r.q_body_from_eci = Eigen::Quaterniond(Eigen::AngleAxisd(-(w0 * t + 0.5 * e * t * t), kAxis)) * q0;
  r.w_body_eci_rad_s = (w0 + e * t) * kAxis;
  r.eps_body_eci_rad_s2 = e * kAxis;
  return r;
}

TEST(PdLyapunovController, OnTheReferenceOnlyTheFeedForward) {
  const PdLyapunovController c(inertia(), kGains, false);
  const ReferenceAttitude ref = reference(30.0);
  const Eigen::Vector3d h(0.01, -0.02, 0.005), r(7e6, 0, 0);
  const ControlOutput out = c.compute(ref.q_body_from_eci, ref.w_body_eci_rad_s, h, ref, r);
  const Eigen::Vector3d& w = ref.w_body_eci_rad_s;
  // Euler with wheels: J w' + w x (J w + h) = M, so following w' = eps needs this torque.
  const Eigen::Vector3d needed = inertia() * ref.eps_body_eci_rad_s2 + w.cross(inertia() * w + h);
  EXPECT_LT((out.torque_body_N_m - needed).norm(), 1e-15);
  EXPECT_LT(out.error.angle_rad, 1e-7);
  EXPECT_NEAR(out.lyapunov_J, 0.0, 1e-12);
  // The gravity-gradient estimate is subtracted (it cancels the torque the model predicts).
  const PdLyapunovController gg(inertia(), kGains, true);
  const ControlOutput with = gg.compute(ref.q_body_from_eci, ref.w_body_eci_rad_s, h, ref, r);
  const Eigen::Vector3d torque_gg = gravity_gradient_torque_N_m(inertia(), ref.q_body_from_eci * r);
  EXPECT_GT(torque_gg.norm(), 1e-8);
  EXPECT_LT((with.torque_body_N_m - (needed - torque_gg)).norm(), 1e-15);
}

TEST(PdLyapunovController, SmallErrorsGiveRestoringTorques) {
  const PdLyapunovController c(Eigen::Matrix3d::Identity(), kGains, false);
  ReferenceAttitude ref;  // inertial, at rest
  // Body = reference turned by alpha: q_body = rot(alpha) applied as q_body_from_eci = rot(-alpha) q_ref.
  const Eigen::Vector3d alpha(2e-4, -1e-4, 3e-4);
  const Eigen::Quaterniond q_body(Eigen::AngleAxisd(-alpha.norm(), alpha.normalized()));
  const ControlOutput a = c.compute(q_body, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), ref, Eigen::Vector3d(7e6, 0, 0));
  EXPECT_LT((a.error.rotation_vector_rad - alpha).norm(), 1e-12);
  EXPECT_LT((a.torque_body_N_m + 2.0 * kGains.k_a_N_m * alpha).norm(), 1e-6 * 2.0 * kGains.k_a_N_m * alpha.norm());
  // Rate error alone: -k_w w_rel.
  const Eigen::Vector3d dw(1e-3, 2e-3, -1e-3);
  const ControlOutput b = c.compute(Eigen::Quaterniond::Identity(), dw, Eigen::Vector3d::Zero(), ref, Eigen::Vector3d(7e6, 0, 0));
  EXPECT_LT((b.torque_body_N_m - (dw.cross(dw) - kGains.k_w_N_m_s * dw)).norm(), 1e-15);
}

struct BodyState {
  Eigen::Quaterniond q;  // q_body_from_eci
  Eigen::Vector3d w;     // body axes
};

BodyState derivative(const PdLyapunovController& c, const BodyState& s, double t, Eigen::Vector4d& dq) {
  const ControlOutput u = c.compute(s.q, s.w, Eigen::Vector3d::Zero(), reference(t), Eigen::Vector3d(7e6, 0, 0));
  const Eigen::Matrix3d J = inertia();
  const Eigen::Quaterniond omega(0.0, s.w.x(), s.w.y(), s.w.z());
  const Eigen::Quaterniond qd = omega * s.q;
  dq = -0.5 * qd.coeffs();
  return {Eigen::Quaterniond::Identity(), J.ldlt().solve(u.torque_body_N_m - s.w.cross(J * s.w))};
}

TEST(PdLyapunovController, ClosedLoopDecreasesTheLyapunovFunction) {
  const PdLyapunovController c(inertia(), kGains, false);
  BodyState s{Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized())) *
                  reference(0.0).q_body_from_eci,
              Eigen::Vector3d(0.02, -0.01, 0.015)};
  const double dt = 0.02;
  auto V = [&](const BodyState& b, double t) {
    return c.compute(b.q, b.w, Eigen::Vector3d::Zero(), reference(t), Eigen::Vector3d(7e6, 0, 0));
  };
  const double V0 = V(s, 0.0).lyapunov_J;
  double prev = V0, worst_rise = 0.0, worst_rate_mismatch = 0.0, largest_rate = 0.0;
  for (int k = 0; k < 15000; ++k) {  // 300 s
    const double t = k * dt;
    auto add = [](const BodyState& b, const Eigen::Vector4d& dq, const Eigen::Vector3d& dw, double h) {
      BodyState o;
      o.q.coeffs() = b.q.coeffs() + h * dq;
      o.w = b.w + h * dw;
      return o;
    };
    Eigen::Vector4d q1, q2, q3, q4;
    const Eigen::Vector3d w1 = derivative(c, s, t, q1).w;
    const Eigen::Vector3d w2 = derivative(c, add(s, q1, w1, dt / 2), t + dt / 2, q2).w;
    const Eigen::Vector3d w3 = derivative(c, add(s, q2, w2, dt / 2), t + dt / 2, q3).w;
    const Eigen::Vector3d w4 = derivative(c, add(s, q3, w3, dt), t + dt, q4).w;
    const ControlOutput before = V(s, t);
    s.q.coeffs() += dt / 6 * (q1 + 2 * q2 + 2 * q3 + q4);
    s.q.normalize();
    s.w += dt / 6 * (w1 + 2 * w2 + 2 * w3 + w4);
    const ControlOutput after = V(s, t + dt);
    worst_rise = std::max(worst_rise, after.lyapunov_J - prev);
    // 000 eq 8: V' = -k_w |w_rel|^2 (trapezoid over the step).
    const double predicted = -kGains.k_w_N_m_s * 0.5 *
                             (before.error.w_rel_body_rad_s.squaredNorm() + after.error.w_rel_body_rad_s.squaredNorm());
    const double measured = (after.lyapunov_J - before.lyapunov_J) / dt;
    worst_rate_mismatch = std::max(worst_rate_mismatch, std::abs(measured - predicted));
    largest_rate = std::max(largest_rate, std::abs(predicted));
    prev = after.lyapunov_J;
  }
  const ControlOutput end = V(s, 300.0);
  std::printf("[ figures ] PD loop: V %.3g -> %.3g, attitude error %.3g rad, worst rise %.3g, worst "
              "|V' + k_w w_rel^2| %.3g of its largest %.3g\n", V0, end.lyapunov_J, end.error.angle_rad,
              worst_rise, worst_rate_mismatch, largest_rate);
  EXPECT_LE(worst_rise, 1e-12 * V0);
  EXPECT_LT(worst_rate_mismatch, 1e-3 * largest_rate);
  EXPECT_LT(end.lyapunov_J, 1e-4 * V0);
  EXPECT_LT(end.error.angle_rad, 1e-2 * 0.3);
}

}  // namespace
}  // namespace vizir
