// 001 eqs 4-9: the 7th-order MRP polynomials meet their conditions, glue C2, switch shadow sets
// only at joins, measure a constant offset exactly, and on 001's table-1 route are at least as
// accurate as the seed's table 1.
#include "core/guidance/mrp_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/earth/constants.hpp"
#include "core/guidance/guidance_plan.hpp"
#include "core/guidance/guidance_representation.hpp"
#include "core/math/mrp.hpp"
#include "core/math/quaternion_kinematics.hpp"
#include "tests/core/guidance/route_test_support.hpp"

namespace vizir {
namespace {

// Lambda(t) = exp(k t / 2 axis(t)) with w = 2 conj(L) L' computed by differences.
AttitudeSample spin(double t) {
  auto q = [](double x) {
    const Eigen::Vector3d axis(std::sin(0.05 * x), 0.3, std::cos(0.04 * x));
    return Eigen::Quaterniond(Eigen::AngleAxisd(0.2 * x, axis.normalized()));
  };
  auto w = [&](double x) {
    const double h = 1e-4;
    Eigen::Quaterniond d((q(x + h).coeffs() - q(x - h).coeffs()) / (2 * h));
    return Eigen::Vector3d(2.0 * (q(x).conjugate() * d).vec());
  };
  const double h = 1e-3;
  return {q(t), w(t), (w(t + h) - w(t - h)) / (2 * h)};
}

TEST(MrpFit, MeetsItsConditionsAndGluesSmoothly) {
  const MrpRepresentation rep(spin, 0.0, 40.0, 10.0);
  ASSERT_EQ(rep.intervals().size(), 4u);
  for (const MrpInterval& iv : rep.intervals()) {
    for (int p = 0; p < 4; ++p) {
      const double t = iv.t0_s + (iv.t1_s - iv.t0_s) * p / 3.0;
      EXPECT_LT(angleBetween(quaternionFromMrp(iv.sigma(t)), spin(t).q), 1e-12) << t;
    }
    for (double t : {iv.t0_s, iv.t1_s}) {
      const AttitudeSample a = rep.at(t < iv.t1_s ? t : t - 1e-12);
      EXPECT_LT((a.w_rad_s - spin(t).w_rad_s).norm(), 1e-9) << t;
      EXPECT_LT((a.eps_rad_s2 - spin(t).eps_rad_s2).norm(), 1e-7) << t;
    }
  }
  // The spin turns 0.2 rad/s: 8 rad in 40 s, past 2 pi: the shadow set must switch at a join.
  bool switched = false;
  for (size_t i = 1; i < rep.intervals().size(); ++i) {
    const MrpInterval &a = rep.intervals()[i - 1], &b = rep.intervals()[i];
    const Eigen::Vector3d sa = a.sigma(a.t1_s), sb = b.sigma(b.t0_s);
    if ((sa - sb).norm() > 1e-6) {
      switched = true;
      EXPECT_LT((mrpShadow(sa) - sb).norm(), 1e-9);
    }
    // |sigma| <= 1 at the middle; elsewhere at most tan((pi + 1 rad) / 4), the spin turning
    // 1 rad in half an interval.
    for (const MrpInterval* iv : {&a, &b}) {
      EXPECT_LE(iv->sigma(0.5 * (iv->t0_s + iv->t1_s)).norm(), 1.0 + 1e-9);
      for (double t = iv->t0_s; t <= iv->t1_s; t += 0.5)
        EXPECT_LE(iv->sigma(t).norm(), std::tan((kPi + 1.0) / 4.0) + 1e-6);
    }
  }
  EXPECT_TRUE(switched);
}

TEST(MrpFit, ConstantOffsetHasZeroRateError) {
  const Eigen::Quaterniond E0(Eigen::AngleAxisd(1e-3, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()));
  const AttitudeSample exact = spin(3.0);
  AttitudeSample approx = exact;
  approx.q = exact.q * E0;  // Lambda_a = Lambda o E0: body_a fixed in body
  approx.w_rad_s = E0.conjugate().toRotationMatrix() * exact.w_rad_s;
  Eigen::Vector3d dphi, dw;
  mrpErrors(exact, approx, &dphi, &dw);
  EXPECT_NEAR(dphi.norm(), 1e-3, 1e-9);
  EXPECT_LT(dw.norm(), 1e-15);
  // The seed's C_e = I - 2 [e x] Q_e^T, Q_e = e0 I + [e x], leaves 2 |e| |w| = 2e-4 rad/s here.
  const Eigen::Quaterniond E = exact.q.conjugate() * approx.q;
  const Eigen::Matrix3d ex = skew(E.vec());
  const Eigen::Matrix3d Ce = Eigen::Matrix3d::Identity() -
                             2.0 * ex * (E.w() * Eigen::Matrix3d::Identity() + ex).transpose();
  EXPECT_GT((exact.w_rad_s - Ce * approx.w_rad_s).norm(), 0.5 * 1e-3 * exact.w_rad_s.norm());
}

// 001 table 1: T, max angle error (arcsec), max rate error (deg/s).
struct TableRow {
  double T_s, angle_arcsec, rate_deg_s;
  double measured_angle_arcsec, measured_rate_deg_s;  ///< ours (README), for the tight check
};

TEST(MrpFit, AtLeastAsAccurateAsTable1) {
  Mission m = test::demoMission();
  GuidanceOptions options;
  options.only_route = 0;  // 001's setting: SSO 600 km, node 131 deg, 535 s, roll -30, pitch 20
  const auto plan = GuidancePlan::compute(m, options);
  const TableRow seed[] = {{4, 2e-4, 1.5e-7, 4.8e-7, 6.5e-10}, {10, 2e-3, 4e-7, 1.2e-6, 6.5e-10},
                           {20, 0.01, 1.5e-6, 6.1e-6, 1.0e-9}, {40, 0.03, 2e-6, 7.2e-4, 4.46e-8},
                           {80, 1.5, 6e-5, 0.379, 1.14e-5}};
  for (const TableRow& row : seed) {
    const auto rep = representGuidance(*plan, row.T_s, 0.01);
    ASSERT_EQ(rep.size(), 1u);
    const double angle = rep[0].max_angle_error_rad * kRadToDeg * 3600.0;
    const double rate = rep[0].max_rate_error_rad_s * kRadToDeg;
    std::printf("T = %4.0f s: angle %.3g arcsec (seed %.3g), rate %.3g deg/s (seed %.3g)\n",
                row.T_s, angle, row.angle_arcsec, rate, row.rate_deg_s);
    EXPECT_LE(angle, row.angle_arcsec) << row.T_s;  // the seed's table
    EXPECT_LE(rate, row.rate_deg_s) << row.T_s;
    // The seed's limits sit up to 400 times above our errors: a regression could grow them
    // that much unseen. The measured errors (README) bound them tightly: within 5 % where the
    // fit's truncation dominates (T >= 40 s); below, the errors are at rounding level
    // (1e-11 rad), so only a factor 3 above the measured value is asked.
    const double tight = row.T_s >= 40 ? 1.05 : 3.0;
    EXPECT_LE(angle, tight * row.measured_angle_arcsec) << row.T_s;
    EXPECT_LE(rate, tight * row.measured_rate_deg_s) << row.T_s;
    if (row.T_s >= 40) {
      EXPECT_GE(angle, row.measured_angle_arcsec / 1.05) << row.T_s;
      EXPECT_GE(rate, row.measured_rate_deg_s / 1.05) << row.T_s;
    }
    EXPECT_EQ(rep[0].intervals.size(), static_cast<size_t>(std::ceil(80.0 / row.T_s - 1e-9)));
  }
}

}  // namespace
}  // namespace vizir
