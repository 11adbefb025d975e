// MRPs (001 eqs 2-3) against the project's quaternion kinematics, and the clamped C2 spline.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/math/cubic_spline.hpp"
#include "core/math/mrp_body.hpp"
#include "core/math/quaternion_kinematics.hpp"

namespace vizir {
namespace {

Eigen::Quaterniond randomQuat(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
}

TEST(Mrp, RoundTripAndShadowSet) {
  std::mt19937 rng(3);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Quaterniond q = randomQuat(rng);
    const Eigen::Vector3d s = mrp_body::mrpFromQuat(q);
    EXPECT_LE(s.norm(), 1.0 + 1e-15);
    EXPECT_LT(mrp_body::quatFromMrp(s).angularDistance(q), 1e-12);
    EXPECT_LT(mrp_body::quatFromMrp(mrp_body::mrpShadow(s)).angularDistance(q), 1e-12);  // same attitude
  }
  // sigma = e tan(theta / 4) for Lambda = conj(q) (001 eq 2).
  const Eigen::Quaterniond q(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(mrp_body::mrpFromQuat(q).z(), -std::tan(0.25), 1e-15);
}

TEST(Mrp, Eq3MatchesQuaternionKinematics) {
  // d/dt of mrp_body::mrpFromQuat(q(t)) with dq/dt = -1/2 (0, w) q must equal 001 eq 3's sigma'.
  std::mt19937 rng(5);
  std::normal_distribution<double> n;
  for (int i = 0; i < 50; ++i) {
    const Eigen::Quaterniond q = randomQuat(rng);
    const Eigen::Vector3d w(n(rng), n(rng), n(rng));
    const double h = 1e-6;
    const Eigen::Vector3d num =
        (mrp_body::mrpFromQuat(propagateConstantRate(q, w, h)) - mrp_body::mrpFromQuat(propagateConstantRate(q, w, -h))) / (2 * h);
    const Eigen::Vector3d s = mrp_body::mrpFromQuat(q);
    EXPECT_LT((mrp_body::mrpRate(s, w) - num).norm(), 1e-7 * (1.0 + num.norm()));
    EXPECT_LT((mrp_body::angularVelocityFromMrpRate(s, mrp_body::mrpRate(s, w)) - w).norm(), 1e-12 * (1.0 + w.norm()));
  }
}

TEST(CubicSpline, ReproducesACubicExactlyWithClampedEnds) {
  // p(t) = c0 + c1 t + c2 t^2 + c3 t^3 on non-uniform knots: the clamped C2 spline is exact.
  auto p = [](double t) { return Eigen::Vector3d(1 + 2 * t - t * t + 0.5 * t * t * t, t * t * t, -t); };
  auto dp = [](double t) { return Eigen::Vector3d(2 - 2 * t + 1.5 * t * t, 3 * t * t, -1.0); };
  std::vector<double> t{0.0, 0.3, 1.0, 1.2, 2.5, 3.0};
  std::vector<Eigen::Vector3d> v;
  for (double x : t) v.push_back(p(x));
  const CubicSpline3 s(t, v, dp(0.0), dp(3.0));
  for (double x = 0.0; x <= 3.0; x += 0.01) {
    EXPECT_LT((s.at(x).p - p(x)).norm(), 1e-12);
    EXPECT_LT((s.at(x).dp - dp(x)).norm(), 1e-11);
  }
}

TEST(CubicSpline, UniformKnotsSatisfy001Rows) {
  // 001: p'_{k-1} + 4 p'_k + p'_{k+1} = 3 (p_{k+1} - p_{k-1}) / T_i on every interior knot.
  std::vector<double> t;
  std::vector<Eigen::Vector3d> v;
  for (int k = 0; k <= 10; ++k) {
    t.push_back(2.0 * k);
    v.push_back(Eigen::Vector3d(std::sin(0.3 * k), std::cos(0.2 * k), k * k));
  }
  const CubicSpline3 s(t, v, Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(-1, 0, 1));
  const auto& d = s.knotDerivatives();
  for (int k = 1; k < 10; ++k)
    EXPECT_LT((d[k - 1] + 4 * d[k] + d[k + 1] - 3 * (v[k + 1] - v[k - 1]) / 2.0).norm(), 1e-12);
  EXPECT_EQ(d.front(), Eigen::Vector3d(1, 2, 3));
  // C2 across knots: second derivatives from both sides agree.
  for (int k = 1; k < 10; ++k)
    EXPECT_NEAR((s.at(t[k] - 1e-9).ddp - s.at(t[k] + 1e-9).ddp).norm(), 0.0, 1e-6);
}

}  // namespace
}  // namespace vizir
