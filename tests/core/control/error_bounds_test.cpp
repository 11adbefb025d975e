// Seed 000 §3.3 bounds against (a) a direct numerical solution of the scalar system under the
// worst bang-bang disturbance and (b) the full nonlinear closed loop with disturbances; §3.4 and
// eq 12 figures.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "core/control/error_bounds.hpp"
#include "core/earth/constants.hpp"
#include "tests/core/control/closed_loop_support.hpp"

namespace vizir {
namespace {

/// RK4 of J x'' + k_w x' + 2 k_a x = M(t), from rest, on [0, T]; returns x(T), x'(T).
std::pair<double, double> simulate_scalar(double J, const ControllerGains& g, const std::function<double(double)>& m,
                                          double T, double h) {
  double x = 0.0, v = 0.0;
  auto acc = [&](double t, double xx, double vv) { return (m(t) - g.k_w_N_m_s * vv - 2 * g.k_a_N_m * xx) / J; };
  const long n = std::lround(T / h);
  for (long i = 0; i < n; ++i) {
    const double t = i * h;
    const double k1x = v, k1v = acc(t, x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(t + 0.5 * h, x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(t + 0.5 * h, x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(t + h, x + h * k3x, v + h * k3v);
    x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return {x, v};
}

/// Impulse response of x and x' (unit impulse of torque), closed form per case.
double impulse(double J, const ControllerGains& g, double t, bool rate) {
  const double gam = g.k_w_N_m_s / (2 * J), w2 = 2 * g.k_a_N_m / J, d = gam * gam - w2;
  const double e = std::exp(-gam * t) / J;
  if (std::abs(d) < 1e-12 * w2) return rate ? e * (1 - gam * t) : e * t;
  if (d > 0) {
    const double p = std::sqrt(d);
    return rate ? e * (std::cosh(p * t) - gam / p * std::sinh(p * t)) : e * std::sinh(p * t) / p;
  }
  const double p = std::sqrt(-d);
  return rate ? e * (std::cos(p * t) - gam / p * std::sin(p * t)) : e * std::sin(p * t) / p;
}

void check_case(double zeta, DampingCase expected) {
  const double J = 0.7, wn = 2 * M_PI * 0.1, mmax = 1e-5;
  const ControllerGains g{0.5 * J * wn * wn, 2 * zeta * wn * J};
  const AxisErrorBound b = axisErrorBound(J, g, mmax);
  EXPECT_EQ(b.damping, expected);
  const double T = 40.0 / (zeta * wn) + 20.0;
  for (bool rate : {false, true}) {
    // Worst case: M(t) = M_max sign h(T - t): the peak at T equals M_max * L1 norm of h.
    auto worst = [&](double t) { return impulse(J, g, T - t, rate) >= 0 ? mmax : -mmax; };
    const auto [x, v] = simulate_scalar(J, g, worst, T, 1e-3);
    const double peak = std::abs(rate ? v : x);
    const double bound = rate ? b.rate_rad_s : b.attitude_rad;
    EXPECT_LE(peak, bound * (1 + 1e-6)) << zeta << (rate ? " rate" : " angle");
    EXPECT_GE(peak, bound * 0.995) << zeta << (rate ? " rate" : " angle");  // tight
    // And a constant and a sinusoidal disturbance stay inside.
    for (auto m : std::vector<std::function<double(double)>>{[&](double) { return mmax; },
                                                             [&](double t) { return mmax * std::sin(wn * t); }}) {
      const auto [x2, v2] = simulate_scalar(J, g, m, T, 1e-3);
      EXPECT_LE(std::abs(rate ? v2 : x2), bound * (1 + 1e-6));
    }
  }
}

TEST(ErrorBounds, OverdampedIsTightUnderWorstBangBang) { check_case(2.0, DampingCase::Overdamped); }
TEST(ErrorBounds, CriticalIsTightUnderWorstBangBang) { check_case(1.0, DampingCase::Critical); }
TEST(ErrorBounds, UnderdampedIsTightUnderWorstBangBang) { check_case(0.3, DampingCase::Underdamped); }

TEST(ErrorBounds, ContinuousAcrossCriticalDamping) {
  const double J = 0.7, wn = 0.5, m = 1e-5;
  auto at = [&](double zeta) { return axisErrorBound(J, {0.5 * J * wn * wn, 2 * zeta * wn * J}, m); };
  const AxisErrorBound lo = at(1 - 1e-5), c = at(1.0), hi = at(1 + 1e-5);
  EXPECT_NEAR(lo.rate_rad_s / c.rate_rad_s, 1.0, 1e-3);
  EXPECT_NEAR(hi.rate_rad_s / c.rate_rad_s, 1.0, 1e-3);
  EXPECT_NEAR(lo.attitude_rad / c.attitude_rad, 1.0, 1e-3);
  EXPECT_NEAR(c.attitude_rad, m / (2 * 0.5 * J * wn * wn), 1e-18);
}

TEST(ErrorBounds, ClosedLoopWithDisturbancesStaysInside) {
  // Seed 000 §4 spacecraft, 600 km circular orbit, GG + aero + magnetic, dead band 1e-7 N m,
  // aligned start, constant-rate reference, no saturation.
  SpacecraftSpec sc;
  sc.min_torque_N_m = 1e-7;
  sc.residual_dipole_A_m2 = {0.3, -0.2, 0.4};
  sc.drag = DragSpec{0.3, 2.2, {0.05, 0.08, -0.1}};
  ControllerSpec ctrl;
  ctrl.bandwidth_hz = 0.1;
  ctrl.damping = 0.70710678118654752;  // underdamped on every axis (the default 0.9 is not)
  DisturbancesSpec dist;
  dist.magnetic = true;
  SimulationSpec sim;
  const ClosedLoop loop(sc, ctrl, dist, sim, test::constant_rate_reference(0.06 * M_PI / 180 * Eigen::Vector3d(0, 1, 0)),
                        test::circular_orbit());
  const ClosedLoopResult r = loop.run(0.0, 1500.0);
  EXPECT_EQ(r.summary.saturated_fraction, 0.0);
  // M_max per axis: what the controller does not compensate (total - its estimate) plus the
  // dead band (a zeroed command is a disturbance of at most min_torque).
  Eigen::Vector3d mmax = Eigen::Vector3d::Zero();
  for (const auto& s : r.samples)
    mmax = mmax.cwiseMax((s.disturbance_total_N_m - s.disturbance_estimate_N_m).cwiseAbs());
  mmax.array() += sc.min_torque_N_m;
  const ErrorBounds b = errorBounds(test::seed_inertia(), loop.controller().gains(), mmax);
  Eigen::Vector3d peak_a = Eigen::Vector3d::Zero(), peak_w = Eigen::Vector3d::Zero();
  for (const auto& s : r.samples) {
    peak_a = peak_a.cwiseMax(s.error_rotation_vector_rad.cwiseAbs());
    peak_w = peak_w.cwiseMax(s.rate_error_body_rad_s.cwiseAbs());
  }
  std::printf("peak/bound attitude %.3f %.3f %.3f rate %.3f %.3f %.3f; bound %.3g %.3g %.3g arcsec\n",
              peak_a(0) / b.attitude_rad(0), peak_a(1) / b.attitude_rad(1), peak_a(2) / b.attitude_rad(2),
              peak_w(0) / b.rate_rad_s(0), peak_w(1) / b.rate_rad_s(1), peak_w(2) / b.rate_rad_s(2),
              b.attitude_rad(0) * 206264.8, b.attitude_rad(1) * 206264.8, b.attitude_rad(2) * 206264.8);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(peak_a(i), b.attitude_rad(i)) << i;
    EXPECT_LE(peak_w(i), b.rate_rad_s(i)) << i;
    EXPECT_GT(peak_a(i), 0.05 * b.attitude_rad(i)) << i;  // the bound is not vacuous
    EXPECT_EQ(b.damping[i], DampingCase::Underdamped);
  }
  EXPECT_GT(mmax.maxCoeff(), 1e-6);  // the disturbances are real
}

TEST(ErrorBounds, PointingImvAndCurvatureEstimates) {
  // Expected values worked out by hand from 000 §3.4 and eq 12 with these numbers (not the
  // code's expressions): range 622 km, |dpsi| = 1e-5 rad -> 6.22 m on the ground.
  EXPECT_NEAR(pointingErrorEstimate_m(622e3, 1e-5), 6.22, 1e-12);
  // f = 6 m, |dpsi| = 1e-5 rad, |dw| = 1e-6 rad/s, w0 = 0.01 rad/s, V = 0.05 m/s:
  // dV2 = f |dpsi| (w0 + w_E) + f |dw| = 6e-5 x 0.0100729212 + 6e-6 = 6.6043752695e-6 m/s,
  // dV3 = dV2 + V |dpsi| = 7.1043752695e-6 m/s.
  const ImvErrorEstimate e = imvErrorEstimate(6.0, 1e-5, 1e-6, 0.01, 0.05);
  EXPECT_NEAR(e.longitudinal_m_s, 6.6043752695e-6, 1e-15);
  EXPECT_NEAR(e.transverse_m_s, 7.1043752695e-6, 1e-15);
  // Invariants: no error, no IMV error; linear in f.
  const ImvErrorEstimate zero = imvErrorEstimate(6.0, 0.0, 0.0, 0.01, 0.05);
  EXPECT_EQ(zero.longitudinal_m_s, 0.0);
  EXPECT_EQ(zero.transverse_m_s, 0.0);
  EXPECT_NEAR(imvErrorEstimate(12.0, 1e-5, 1e-6, 0.01, 0.05).longitudinal_m_s, 2.0 * e.longitudinal_m_s, 1e-18);
  // Seed 000 §4: J diagonal 0.7 .. 0.5, M0 = 1e-3 N m: w_max = sqrt(1e-3 / 0.2) = 0.0707107 rad/s;
  // f = 6 m, V = 50 mm/s, nadir slant range 7000 - 6378.137 km: eq 12,
  // kappa = 3 sqrt(3) f (w_max - 2 w_E) / (8 d V) = 31.1769 x 0.0705648 / 248745.2 = 8.8443670674e-6
  // 1/m (the seed's route has kappa < 1e-6, well inside).
  const double wmax = maxRateEstimate_rad_s(1e-3, test::seed_inertia());
  EXPECT_NEAR(wmax, 7.0710678119e-2, 1e-12);
  const double k = curvatureLimit_1_m(6.0, wmax, 7000e3 - 6378.137e3, 0.05);
  EXPECT_NEAR(k, 8.8443670674e-6, 1e-15);
  // The rate budget spent on the Earth's rotation alone leaves no curvature; halving the
  // range doubles the limit.
  EXPECT_NEAR(curvatureLimit_1_m(6.0, 2 * kEarthRate_rad_s, 621.863e3, 0.05), 0.0, 1e-18);
  EXPECT_NEAR(curvatureLimit_1_m(6.0, wmax, 0.5 * 621.863e3, 0.05), 2.0 * k, 1e-15);
}

}  // namespace
}  // namespace vizir
