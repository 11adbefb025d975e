// Closed loop of seed 000 §3 (eqs 6-8): convergence, tracking, Lyapunov decrease, actuators.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "core/dynamics/eigen_spec.hpp"
#include "core/util/errors.hpp"
#include "tests/core/control/closed_loop_support.hpp"

namespace vizir {
namespace {

using test::IdealSetup;

constexpr double kDeg = M_PI / 180.0;

TEST(ClosedLoop, ConvergesFromFiveDegreesWithConstantReference) {
  SpacecraftSpec sc;  // seed 000 §4: J, M0 = 1e-3 N m (the command saturates at first)
  sc.min_torque_N_m = 0.0;
  ControllerSpec ctrl;
  DisturbancesSpec dist;
  dist.gravity_gradient = dist.aerodynamic = false;
  SimulationSpec sim;
  ClosedLoopOptions o;
  o.initial_attitude_error_deg = Eigen::Vector3d(3.0, -3.0, 2.6458);  // |.| = 5 deg
  const ClosedLoop loop(sc, ctrl, dist, sim, test::constant_reference(), test::circular_orbit(), o);
  const ClosedLoopResult r = loop.run(0.0, 300.0);
  ASSERT_FALSE(r.samples.empty());
  EXPECT_NEAR(r.samples.front().attitude_error_rad, 5.0 * kDeg, 1e-4);
  EXPECT_NEAR(r.samples.back().t_s, 300.0, 1e-9);
  EXPECT_GT(r.summary.saturated_fraction, 0.0);  // 5 deg needs more than 1e-3 N m at first
  EXPECT_LT(r.samples.back().attitude_error_rad, 1e-7);
  EXPECT_LT(r.samples.back().rate_error_rad_s, 1e-8);
}

void expect_tracks(const ReferenceAttitudeFn& ref, double t1, double tol_rad) {
  IdealSetup s;
  ClosedLoopOptions o;
  o.initial_attitude_error_deg = Eigen::Vector3d(1.0, -0.5, 0.7);
  o.initial_rate_error_deg_s = Eigen::Vector3d(0.05, 0.02, -0.03);
  const ClosedLoop loop(s.spacecraft, s.controller, s.disturbances, s.simulation, ref, test::circular_orbit(), o);
  const ClosedLoopResult r = loop.run(0.0, t1);
  EXPECT_GT(r.samples.front().attitude_error_rad, 1.0 * kDeg);
  // Independent check of the final error against the reference itself.
  const ClosedLoopSample& last = r.samples.back();
  const ReferenceAttitude rf = ref(last.t_s);
  const double err = last.q_body_from_eci.angularDistance(rf.q_body_from_eci);
  EXPECT_LT(err, tol_rad);
  EXPECT_NEAR(err, last.attitude_error_rad, 1e-12);
  EXPECT_LT(last.rate_error_rad_s, tol_rad);
  EXPECT_LT((last.w_body_eci_rad_s - rf.w_body_eci_rad_s).norm(), 10 * tol_rad);
}

TEST(ClosedLoop, TracksConstantRateReference) {
  expect_tracks(test::constant_rate_reference(0.5 * kDeg * Eigen::Vector3d(1, 2, -1).normalized()), 150.0, 1e-9);
}

TEST(ClosedLoop, TracksSlewingReference) {
  // 20 deg slew in 60 s about an oblique axis, then hold; check at the end of the slew too.
  const auto ref = test::slew_reference(Eigen::Vector3d(0.3, -1, 0.5), 20 * kDeg, 120.0);
  expect_tracks(ref, 240.0, 1e-9);
}

TEST(ClosedLoop, TracksConingReference) {
  // Rate direction turns in reference axes: exercises J [w_rel]x A w_ref and J A w_ref'.
  expect_tracks(test::coning_reference(0.5 * kDeg, Eigen::Vector3d(1, 0, 0.2), 0.3 * kDeg, Eigen::Vector3d(0, 0, 1)),
                200.0, 5e-8);  // residual of the 0.1 s zero-order hold on a turning rate
}

TEST(ClosedLoop, LyapunovFunctionIsNonIncreasingWithoutDisturbances) {
  IdealSetup s;
  s.controller.period_s = 0.01;  // control at every step: the continuous law of 000 eq 7
  ClosedLoopOptions o;
  o.initial_attitude_error_deg = Eigen::Vector3d(20.0, -10.0, 15.0);
  o.initial_rate_error_deg_s = Eigen::Vector3d(0.5, -0.3, 0.2);
  const ClosedLoop loop(s.spacecraft, s.controller, s.disturbances, s.simulation,
                        test::coning_reference(0.5 * kDeg, Eigen::Vector3d(1, 0, 0.2), 0.3 * kDeg,
                                               Eigen::Vector3d(0, 0, 1)),
                        test::circular_orbit(), o);
  const ClosedLoopResult r = loop.run(0.0, 200.0);
  const double v0 = r.samples.front().lyapunov_J;
  ASSERT_GT(v0, 0.0);
  int increases = 0;
  for (size_t i = 1; i < r.samples.size(); ++i)
    if (r.samples[i].lyapunov_J > r.samples[i - 1].lyapunov_J + 1e-12 * v0) ++increases;
  EXPECT_EQ(increases, 0);
  EXPECT_LT(r.samples.back().lyapunov_J, 1e-10 * v0);
  // V' = -k_w |w_rel|^2 (000 §3.1): the whole decrease equals the integral (trapezoid rule).
  double integral = 0.0;
  for (size_t i = 1; i < r.samples.size(); ++i)
    integral += 0.5 * (r.samples[i].t_s - r.samples[i - 1].t_s) *
                (r.samples[i].rate_error_body_rad_s.squaredNorm() + r.samples[i - 1].rate_error_body_rad_s.squaredNorm());
  const double decrease = v0 - r.samples.back().lyapunov_J;
  // 0.2 % off: the command is held over each 0.01 s step (ZOH), not continuous.
  EXPECT_NEAR(decrease / (loop.controller().gains().k_w_N_m_s * integral), 1.0, 5e-3);
}

TEST(ClosedLoop, StabilisingSignOfS) {
  // The stiffness torque -k_a S must turn the body back to the reference: for a small error
  // rotation alpha about x the command's x component is about -2 k_a alpha_x.
  IdealSetup s;
  ClosedLoopOptions o;
  o.initial_attitude_error_deg = Eigen::Vector3d(0.1, 0.0, 0.0);
  const ClosedLoop loop(s.spacecraft, s.controller, s.disturbances, s.simulation, test::constant_reference(),
                        test::circular_orbit(), o);
  const ClosedLoopResult r = loop.run(0.0, 1.0);
  const double ka = loop.controller().gains().k_a_N_m;
  EXPECT_NEAR(r.samples.front().torque_commanded_N_m.x() / (-2.0 * ka * 0.1 * kDeg), 1.0, 1e-5);
  EXPECT_NEAR(r.samples.front().error_rotation_vector_rad.x(), 0.1 * kDeg, 1e-12);
}

TEST(ClosedLoop, BandwidthGivesRequestedNaturalFrequency) {
  IdealSetup s;
  s.controller.bandwidth_hz = 0.05;
  s.controller.damping = 0.2;
  s.simulation.step_s = 0.01;
  s.controller.period_s = 0.01;
  // Step (initial error) about the principal axis of the largest moment.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(test::seed_inertia());
  const Eigen::Vector3d e = es.eigenvectors().col(2);
  ClosedLoopOptions o;
  o.initial_attitude_error_deg = 0.5 * e;
  const ClosedLoop loop(s.spacecraft, s.controller, s.disturbances, s.simulation, test::constant_reference(),
                        test::circular_orbit(), o);
  const ClosedLoopResult r = loop.run(0.0, 80.0);
  // Zero crossings and peaks of the error projected on e.
  std::vector<double> crossings, peaks;
  for (size_t i = 1; i + 1 < r.samples.size(); ++i) {
    const double x0 = r.samples[i].error_rotation_vector_rad.dot(e);
    const double x1 = r.samples[i + 1].error_rotation_vector_rad.dot(e);
    if ((x0 > 0) != (x1 > 0))
      crossings.push_back(r.samples[i].t_s + (r.samples[i + 1].t_s - r.samples[i].t_s) * x0 / (x0 - x1));
    const double xm = r.samples[i - 1].error_rotation_vector_rad.dot(e);
    if (std::abs(x0) > std::abs(xm) && std::abs(x0) >= std::abs(x1)) peaks.push_back(std::abs(x0));
  }
  ASSERT_GE(crossings.size(), 4u);
  ASSERT_GE(peaks.size(), 3u);
  const double wd = M_PI * (crossings.size() - 1) / (crossings.back() - crossings.front());
  const double delta = std::log(peaks[0] / peaks[1]);
  const double zeta = delta / std::sqrt(M_PI * M_PI + delta * delta);  // half-cycle decrement
  const double wn = wd / std::sqrt(1 - zeta * zeta);
  EXPECT_NEAR(wn / (2 * M_PI * 0.05), 1.0, 0.01);
  EXPECT_NEAR(zeta, 0.2, 0.01);
}

TEST(ClosedLoop, DeadBandGivesZeroAppliedTorque) {
  IdealSetup s;
  s.spacecraft.min_torque_N_m = 1e-7;
  ClosedLoopOptions o;
  o.initial_attitude_error_deg = Eigen::Vector3d(1e-7, -1e-7, 5e-8);  // 2 k_a alpha ~ 5e-10 N m
  const ClosedLoop loop(s.spacecraft, s.controller, s.disturbances, s.simulation, test::constant_reference(),
                        test::circular_orbit(), o);
  const ClosedLoopResult r = loop.run(0.0, 10.0);
  for (const auto& smp : r.samples) {
    EXPECT_GT(smp.torque_commanded_N_m.norm(), 0.0);
    EXPECT_EQ(smp.torque_applied_N_m, Eigen::Vector3d::Zero());
  }
  // The error stays (no torque acts): the dead band's small jumps of 000 figs 6-7.
  EXPECT_NEAR(r.samples.back().attitude_error_rad, r.samples.front().attitude_error_rad, 1e-12);
}

TEST(ClosedLoop, WheelTorqueAndMomentumLimitsAreRespected) {
  IdealSetup s;
  s.spacecraft.wheels = WheelsSpec{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, 2e-4, 4e-3};
  ClosedLoopOptions o;
  o.initial_attitude_error_deg = Eigen::Vector3d(5.0, 0.0, -3.0);
  o.initial_rate_error_deg_s = Eigen::Vector3d(0.6, 0.0, 0.0);  // J_xx w = 7.3e-3 > 4e-3 N m s
  const ClosedLoop loop(s.spacecraft, s.controller, s.disturbances, s.simulation, test::constant_reference(),
                        test::circular_orbit(), o);
  const ClosedLoopResult r = loop.run(0.0, 200.0);
  bool reached_limit = false;
  for (const auto& smp : r.samples) {
    EXPECT_LE(smp.wheel_momentum_N_m_s.cwiseAbs().maxCoeff(), 4e-3 * (1 + 1e-12));
    EXPECT_LE(smp.torque_applied_N_m.cwiseAbs().maxCoeff(), 2e-4 * (1 + 1e-12));
    if (smp.wheel_momentum_N_m_s.cwiseAbs().maxCoeff() >= 4e-3 * (1 - 1e-9)) {
      reached_limit = true;
      EXPECT_TRUE(smp.saturated);
    }
  }
  EXPECT_TRUE(reached_limit);
  EXPECT_GT(r.summary.saturated_fraction, 0.1);
  // Total angular momentum in ECI is conserved without external torques.
  auto l_eci = [&](const ClosedLoopSample& smp) {
    return Eigen::Vector3d(smp.q_body_from_eci.conjugate() *
                           (test::seed_inertia() * smp.w_body_eci_rad_s + smp.wheel_momentum_body_N_m_s));
  };
  EXPECT_LT((l_eci(r.samples.back()) - l_eci(r.samples.front())).norm(), 1e-12);
}

TEST(ClosedLoop, PyramidWheelsTrackLikeTheTorquer) {
  IdealSetup s;
  WheelsSpec w;
  for (const auto& a : pyramidWheelAxes(54.7356, 2)) w.axes_body.push_back({a.x(), a.y(), a.z()});
  w.max_torque_N_m = 1.0;
  w.max_momentum_N_m_s = 10.0;
  s.spacecraft.wheels = w;
  ClosedLoopOptions o;
  o.initial_attitude_error_deg = Eigen::Vector3d(2.0, 1.0, -1.0);
  const ClosedLoop loop(s.spacecraft, s.controller, s.disturbances, s.simulation,
                        test::constant_rate_reference(0.5 * kDeg * Eigen::Vector3d(0, 1, 0)), test::circular_orbit(), o);
  const ClosedLoopResult r = loop.run(0.0, 150.0);
  EXPECT_EQ(r.samples.back().wheel_momentum_N_m_s.size(), 4);
  EXPECT_LT(r.samples.back().attitude_error_rad, 1e-8);  // ZOH residual: h_w keeps changing
  EXPECT_GT(r.samples.back().wheel_momentum_body_N_m_s.norm(), 1e-4);  // the wheels took momentum
}

TEST(ClosedLoop, InvalidStepsAreInputErrors) {
  IdealSetup s;
  auto make = [&] {
    return ClosedLoop(s.spacecraft, s.controller, s.disturbances, s.simulation, test::constant_reference(),
                      test::circular_orbit());
  };
  s.simulation.step_s = 0.2;
  s.controller.period_s = 0.1;
  EXPECT_THROW(make(), InputError);
  s.simulation.step_s = 0.03;
  EXPECT_THROW(make(), InputError);  // 0.1 is not a multiple of 0.03
  s.simulation.step_s = 0.025;
  EXPECT_NO_THROW(make());
  s.simulation.step_s = -0.01;
  EXPECT_THROW(make(), InputError);
  s.simulation.step_s = 0.01;
  s.controller.k_a_N_m = 0.1;  // k_w missing
  EXPECT_THROW(make(), InputError);
  s.controller.k_w_N_m_s = 0.5;
  EXPECT_NO_THROW(make());
  s.controller.bandwidth_hz = 0.1;  // both ways at once
  EXPECT_THROW(make(), InputError);
}

TEST(ClosedLoop, ProgressCancelAndOutputStep) {
  IdealSetup s;
  std::atomic<bool> cancel{false};
  double last = 0.0;
  int calls = 0;
  ClosedLoopOptions o;
  o.output_step_s = 1.0;
  o.progress.report = [&](double f, const std::string&) {
    EXPECT_GE(f, last);
    last = f;
    ++calls;
  };
  const ClosedLoop loop(s.spacecraft, s.controller, s.disturbances, s.simulation, test::constant_reference(),
                        test::circular_orbit(), o);
  const ClosedLoopResult r = loop.run(0.0, 10.05);
  EXPECT_NEAR(last, 1.0, 1e-12);
  EXPECT_GT(calls, 10);
  ASSERT_EQ(r.samples.size(), 12u);  // 0, 1, ..., 10, and 10.05
  EXPECT_NEAR(r.samples[3].t_s, 3.0, 1e-12);
  EXPECT_NEAR(r.samples.back().t_s, 10.05, 1e-12);
  EXPECT_EQ(r.summary.integration_steps, 1005);

  ClosedLoopOptions oc;
  oc.progress.cancel = &cancel;
  double reached = 0.0;
  oc.progress.report = [&](double f, const std::string&) {
    reached = f;
    if (f > 0.5) cancel = true;
  };
  const ClosedLoop loop2(s.spacecraft, s.controller, s.disturbances, s.simulation, test::constant_reference(),
                         test::circular_orbit(), oc);
  EXPECT_THROW(loop2.run(0.0, 100.0), Cancelled);  // the one way a computation stops
  EXPECT_GT(reached, 0.5);
  EXPECT_LT(reached, 0.6);  // it stopped at the next control period, not at the end
}

}  // namespace
}  // namespace vizir

namespace vizir {
namespace {

TEST(ClosedLoop, InertiaErrorIsOnlyInTheController) {
  test::IdealSetup s;
  s.disturbances.inertia_error_kg_m2 = {{{0.05, 0.01, 0.0}, {0.01, -0.03, 0.0}, {0.0, 0.0, 0.02}}};
  ClosedLoopOptions o;
  o.initial_attitude_error_deg = Eigen::Vector3d(2.0, -1.0, 1.0);
  const auto ref = test::constant_rate_reference(0.5 * M_PI / 180 * Eigen::Vector3d(1, 1, 0).normalized());
  const ClosedLoop loop(s.spacecraft, s.controller, s.disturbances, s.simulation, ref, test::circular_orbit(), o);
  EXPECT_LT((loop.inertia_truth_kg_m2() - test::seed_inertia()).norm(), 1e-15);
  EXPECT_NEAR(loop.controller().inertia_kg_m2()(0, 0), 0.65, 1e-15);
  EXPECT_NEAR(loop.controller().inertia_kg_m2()(0, 1), -0.008, 1e-15);
  const ClosedLoopResult r = loop.run(0.0, 200.0);
  // The unmodelled inertia torque of 000 §3.2 (M_in; here steady, w_rel = 0, w_ref' = 0):
  // J w_rel' + k_w w_rel + k_a S = -w x (dJ w), so the steady error is alpha = -w x dJ w / (2 k_a).
  // (With dJ = 0 this setup converges below 1e-9 rad: TracksConstantRateReference.)
  const ClosedLoopSample& last = r.samples.back();
  Eigen::Matrix3d dj = toEigen(s.disturbances.inertia_error_kg_m2);
  const Eigen::Vector3d w = last.w_body_eci_rad_s;
  const Eigen::Vector3d expected = -w.cross(dj * w) / (2 * loop.controller().gains().k_a_N_m);
  EXPECT_GT(expected.norm(), 1e-6);
  EXPECT_LT((last.error_rotation_vector_rad - expected).norm(), 0.02 * expected.norm());
}

}  // namespace
}  // namespace vizir
