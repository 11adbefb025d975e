// core/telemetry/attitude_spline (001 eqs 2-4): through its samples (attitude and, when known,
// rate), a constant-rate rotation between samples recovered with the error order of a cubic
// spline (x16 on halving the spacing), and a rotation past 180 deg (shadow-set switch: a new
// piece) stays continuous in attitude and rate. rateBetween inverts a constant-rate rotation.
#include <gtest/gtest.h>

#include <cmath>

#include "core/telemetry/attitude_spline.hpp"

namespace vizir {
namespace {

const Eigen::Vector3d kW = Eigen::Vector3d(0.2, -0.6, 0.5).normalized() * 0.02;  // rad/s, body axes
const Eigen::Quaterniond kQ0(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));

// Constant body rate w: dq/dt = -1/2 (0, w) q for q_body_from_eci, so q(t) = rot(-|w| t, w) q0.
Eigen::Quaterniond truth(double t) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(-kW.norm() * t, kW.normalized())) * kQ0;
}

double arcsec(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b) * 206264.80624709636;
}

AttitudeSpline sampled(double step_s, double span_s, bool rates) {
  std::vector<double> t;
  std::vector<AttitudeKinematicState> s;
  for (double x = 0.0; x <= span_s + 1e-9; x += step_s) {
    t.push_back(x);
    s.push_back({truth(x), kW});
  }
  return AttitudeSpline(t, s, rates);
}

TEST(AttitudeSpline, ThroughItsSamples) {
  const AttitudeSpline a = sampled(10.0, 200.0, true);
  for (double t = 0.0; t <= 200.0; t += 10.0) {
    EXPECT_LT(arcsec(a.at(t).q_body_from_eci, truth(t)), 1e-6) << t;
    // The known rates clamp the ends; inside, the spline's own slope (C2) is within 2e-5 of it.
    EXPECT_LT((a.at(t).w_body_eci_rad_s - kW).norm(), t == 0.0 || t == 200.0 ? 1e-10 : 2e-5 * kW.norm()) << t;
  }
  // Clamped to the span.
  EXPECT_LT(arcsec(a.at(-50.0).q_body_from_eci, truth(0.0)), 1e-6);
  EXPECT_LT(arcsec(a.at(500.0).q_body_from_eci, truth(200.0)), 1e-6);
}

double worstBetween(const AttitudeSpline& a, double step_s, double span_s) {
  double worst = 0.0;
  for (double t = 0.5 * step_s; t < span_s; t += step_s) worst = std::max(worst, arcsec(a.at(t).q_body_from_eci, truth(t)));
  return worst;
}

TEST(AttitudeSpline, ConstantRateBetweenSamplesConvergesAtFourthOrder) {
  // 0.02 rad/s sampled every 20 s turns 23 deg between samples.
  const double e20 = worstBetween(sampled(20.0, 400.0, true), 20.0, 400.0);
  const double e10 = worstBetween(sampled(10.0, 400.0, true), 10.0, 400.0);
  const double e10_free = worstBetween(sampled(10.0, 400.0, false), 10.0, 400.0);
  std::printf("[ figures ] attitude spline, constant rate 0.02 rad/s: %.3g arcsec (20 s), %.3g (10 s), "
              "%.3g (10 s, rates unknown)\n", e20, e10, e10_free);
  EXPECT_NEAR(std::log2(e20 / e10), 4.0, 0.5);
  EXPECT_LT(e10, 60.0);
  EXPECT_LT(e10_free, 2.0 * e10 + 1.0);  // the rates help at the ends only
  // The rate between samples too.
  const AttitudeSpline a = sampled(10.0, 400.0, true);
  double worst_w = 0.0;
  for (double t = 5.0; t < 400.0; t += 10.0) worst_w = std::max(worst_w, (a.at(t).w_body_eci_rad_s - kW).norm());
  EXPECT_LT(worst_w, 1e-3 * kW.norm() * 10.0);
}

TEST(AttitudeSpline, ShadowSetSwitchKeepsAttitudeAndRateContinuous) {
  // 0.02 rad/s for 400 s = 458 deg: at least one switch to the shadow set.
  const AttitudeSpline a = sampled(5.0, 400.0, true);
  EXPECT_GT(a.pieces(), 1u);
  double worst_q = 0.0, worst_step = 0.0, worst_w = 0.0;
  AttitudeKinematicState prev = a.at(0.0);
  for (double t = 0.05; t <= 400.0; t += 0.05) {
    const AttitudeKinematicState s = a.at(t);
    worst_q = std::max(worst_q, arcsec(s.q_body_from_eci, truth(t)));
    worst_step = std::max(worst_step, arcsec(s.q_body_from_eci, prev.q_body_from_eci));
    worst_w = std::max(worst_w, (s.w_body_eci_rad_s - prev.w_body_eci_rad_s).norm());
    prev = s;
  }
  // 0.05 s at 0.02 rad/s turns 206 arcsec: no step beyond that, no jump of the rate.
  EXPECT_LT(worst_step, 1.05 * 0.05 * kW.norm() * 206264.8);
  EXPECT_LT(worst_w, 1e-5 * kW.norm() * 100.0);
  EXPECT_LT(worst_q, 20.0);
}

TEST(AttitudeSpline, RateBetweenInvertsAConstantRotation) {
  EXPECT_LT((rateBetween(truth(3.0), truth(8.0), 5.0) - kW).norm(), 1e-14);
  // q and -q are the same attitude.
  Eigen::Quaterniond minus = truth(8.0);
  minus.coeffs() = -minus.coeffs();
  EXPECT_LT((rateBetween(truth(3.0), minus, 5.0) - kW).norm(), 1e-14);
}

}  // namespace
}  // namespace vizir
