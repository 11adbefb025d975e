// The one definitions of core/math: the quintic Hermite basis (exact on quintics, whatever the
// value type), the five-point stencils (exact on quartics, error order 4 measured by halving h)
// and the degree constants.
#include <gtest/gtest.h>

#include <cmath>

#include "core/math/angles.hpp"
#include "core/math/finite_difference.hpp"
#include "core/math/hermite.hpp"

namespace vizir {
namespace {

// p(u) = sum a_k u^k with unrelated coefficients, and its derivatives.
const double kA[6] = {0.4, -1.3, 2.2, 0.7, -0.9, 1.6};
double poly(double u, int order) {
  double s = 0.0;
  for (int k = order; k <= 5; ++k) {
    double f = 1.0;
    for (int m = 0; m < order; ++m) f *= k - m;
    s += kA[k] * f * std::pow(u, k - order);
  }
  return s;
}

TEST(QuinticHermiteBasis, ReproducesAQuinticExactly) {
  const auto c = quinticHermiteCoefficients(poly(0, 0), poly(0, 1), poly(0, 2), poly(1, 0), poly(1, 1), poly(1, 2));
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(c[k], kA[k], 1e-13) << k;  // the coefficients themselves
  for (double u : {0.0, 0.17, 0.5, 0.93, 1.0})
    for (int order = 0; order <= 5; ++order)
      EXPECT_NEAR(quinticDerivativeInU(c, u, order), poly(u, order), 1e-11) << u << " " << order;
}

TEST(QuinticHermiteBasis, VectorsAreTheirComponents) {
  // The same basis on a 4-vector (quaternion tracks) gives each component's scalar basis.
  const Eigen::Vector4d p0(1, 2, 3, 4), d0(-1, 0.5, 0, 2), s0(0.3, -0.2, 1, 0), p1(0, 1, -1, 2),
      d1(1, 1, 1, 1), s1(-0.5, 0, 0.25, 3);
  const auto cv = quinticHermiteCoefficients<Eigen::Vector4d>(p0, d0, s0, p1, d1, s1);
  for (int i = 0; i < 4; ++i) {
    const auto cs = quinticHermiteCoefficients(p0[i], d0[i], s0[i], p1[i], d1[i], s1[i]);
    for (int k = 0; k < 6; ++k) EXPECT_EQ(cv[k][i], cs[k]);
  }
  // The end conditions hold: value, first and second derivative at u = 0 and 1.
  EXPECT_LT((quinticDerivativeInU(cv, 0.0, 0) - p0).norm(), 1e-15);
  EXPECT_LT((quinticDerivativeInU(cv, 1.0, 0) - p1).norm(), 1e-13);
  EXPECT_LT((quinticDerivativeInU(cv, 1.0, 1) - d1).norm(), 1e-12);
  EXPECT_LT((quinticDerivativeInU(cv, 1.0, 2) - s1).norm(), 1e-12);
}

TEST(CentralStencil, ExactOnQuarticsAndFourthOrder) {
  auto quartic = [](double x) { return 0.3 - 1.1 * x + 0.7 * x * x + 0.25 * x * x * x - 0.4 * x * x * x * x; };
  const double x = 0.6, h = 0.1;
  const double d1 = centralFirstDerivative(quartic(x - 2 * h), quartic(x - h), quartic(x + h), quartic(x + 2 * h), h);
  const double d2 = centralSecondDerivative(quartic(x - 2 * h), quartic(x - h), quartic(x), quartic(x + h),
                                            quartic(x + 2 * h), h);
  EXPECT_NEAR(d1, -1.1 + 1.4 * x + 0.75 * x * x - 1.6 * x * x * x, 1e-12);
  EXPECT_NEAR(d2, 1.4 + 1.5 * x - 4.8 * x * x, 1e-10);
  // On exp the errors fall by 2^4 when h halves (h^4 f^(5)/30 and h^4 f^(6)/90).
  auto err = [](double step, bool second) {
    const double y = 0.3;
    auto f = [](double t) { return std::exp(t); };
    const double d = second ? centralSecondDerivative(f(y - 2 * step), f(y - step), f(y), f(y + step), f(y + 2 * step), step)
                            : centralFirstDerivative(f(y - 2 * step), f(y - step), f(y + step), f(y + 2 * step), step);
    return std::abs(d - std::exp(y));
  };
  for (bool second : {false, true}) {
    const double ratio = err(0.2, second) / err(0.1, second);
    EXPECT_NEAR(ratio, 16.0, 0.6) << second;
    EXPECT_NEAR(err(0.2, second), std::pow(0.2, 4) * std::exp(0.3) / (second ? 90.0 : 30.0),
                0.1 * err(0.2, second)) << second;
  }
  // Vectors: the stencil of each component.
  const Eigen::Vector3d v = centralFirstDerivative<Eigen::Vector3d>(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(2, 3, 4),
                                                                     Eigen::Vector3d(4, 5, 6), Eigen::Vector3d(5, 6, 7), 1.0);
  EXPECT_LT((v - Eigen::Vector3d::Constant(1.0)).norm(), 1e-15);
}

TEST(DegreeConstants, ArePiOver180AndItsInverse) {
  EXPECT_EQ(kDegToRad, M_PI / 180.0);
  EXPECT_EQ(kRadToDeg, 180.0 / M_PI);
  EXPECT_EQ(kRadToDeg, 57.29577951308232);  // the literal alignment_law.cpp carried
  EXPECT_NEAR(90.0 * kDegToRad * kRadToDeg, 90.0, 1e-13);
}

}  // namespace
}  // namespace vizir
