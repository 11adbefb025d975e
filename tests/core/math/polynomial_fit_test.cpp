// core/math/polynomial_fit: exact on a polynomial of the fit's degree (values and d/dt off the
// samples), unused rows play no part, the degree drops to what the used rows allow, and with
// noise the solution is the least-squares one (residual orthogonal to every basis polynomial,
// the normal equations written independently here).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/math/polynomial_fit.hpp"

namespace vizir {
namespace {

// Degree-7 polynomial in t (two columns), on times around 1000 s so that the normalisation matters.
double y0(double t) {
  const double x = (t - 1000.0) / 30.0;
  return 2.0 - x + 0.5 * x * x - 0.3 * std::pow(x, 3) + 0.2 * std::pow(x, 5) - 0.05 * std::pow(x, 7);
}
double dy0(double t) {
  const double x = (t - 1000.0) / 30.0;
  return (-1.0 + x - 0.9 * x * x + 1.0 * std::pow(x, 4) - 0.35 * std::pow(x, 6)) / 30.0;
}

TEST(PolynomialFit, ExactOnItsDegree) {
  std::vector<double> t;
  for (int i = 0; i < 21; ++i) t.push_back(970.0 + 3.0 * i);  // 970 .. 1030
  Eigen::MatrixXd y(21, 2);
  for (int i = 0; i < 21; ++i) y.row(i) << y0(t[i]), 4.0 * t[i] - 3.0;
  const PolynomialFit fit = fitPolynomial(t, y, std::vector<char>(21, 1), 7);
  ASSERT_EQ(fit.coeffs.rows(), 8);
  for (double tt : {971.3, 999.9, 1017.2, 1029.5}) {
    EXPECT_NEAR(fit.value(tt)(0), y0(tt), 1e-10) << tt;
    EXPECT_NEAR(fit.derivative(tt)(0), dy0(tt), 1e-10) << tt;
    EXPECT_NEAR(fit.value(tt)(1), 4.0 * tt - 3.0, 1e-9) << tt;
    EXPECT_NEAR(fit.derivative(tt)(1), 4.0, 1e-10) << tt;
  }
}

TEST(PolynomialFit, UnusedRowsPlayNoPart) {
  std::vector<double> t;
  for (int i = 0; i < 15; ++i) t.push_back(i);
  Eigen::MatrixXd y(15, 1);
  for (int i = 0; i < 15; ++i) y(i, 0) = 1.0 + 0.5 * i - 0.02 * i * i;
  std::vector<char> use(15, 1);
  y(4, 0) = 1e6;  // an outlier, not used
  use[4] = 0;
  const PolynomialFit fit = fitPolynomial(t, y, use, 3);
  EXPECT_NEAR(fit.value(4.0)(0), 1.0 + 2.0 - 0.32, 1e-10);
  EXPECT_NEAR(fit.derivative(7.0)(0), 0.5 - 0.28, 1e-10);
}

TEST(PolynomialFit, DegreeDropsToTheUsedRows) {
  // Three used rows and degree 7 asked: the interpolating parabola through them.
  const std::vector<double> t = {0.0, 1.0, 2.0, 3.0, 4.0};
  Eigen::MatrixXd y(5, 1);
  y << 1.0, 99.0, 3.0, 99.0, 9.0;  // rows 1 and 3 unused
  const std::vector<char> use = {1, 0, 1, 0, 1};
  const PolynomialFit fit = fitPolynomial(t, y, use, 7);
  EXPECT_EQ(fit.coeffs.rows(), 3);
  // Through (0,1), (2,3), (4,9): p(t) = 1 + t^2/2 (hand-solved).
  for (double tt : {0.0, 1.0, 2.0, 3.0, 4.0}) EXPECT_NEAR(fit.value(tt)(0), 1.0 + tt * tt / 2, 1e-12);
}

TEST(PolynomialFit, NoisyDataGiveTheLeastSquaresSolution) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<double> t;
  Eigen::MatrixXd y(60, 1);
  for (int i = 0; i < 60; ++i) {
    t.push_back(0.5 * i);
    y(i, 0) = std::sin(0.1 * i) + 0.1 * n01(rng);
  }
  const PolynomialFit fit = fitPolynomial(t, y, std::vector<char>(60, 1), 4);
  // Normal equations: sum_i r_i t_i^k = 0 for k = 0..4 (any basis of the same space).
  for (int k = 0; k <= 4; ++k) {
    double s = 0.0, scale = 0.0;
    for (int i = 0; i < 60; ++i) {
      const double tk = std::pow((t[i] - 14.75) / 14.75, k);
      s += (y(i, 0) - fit.value(t[i])(0)) * tk;
      scale += std::abs(y(i, 0)) * std::abs(tk);
    }
    EXPECT_LT(std::abs(s), 1e-12 * scale) << k;
  }
  // And not the interpolant: the residual is of the noise's size.
  double rms = 0.0;
  for (int i = 0; i < 60; ++i) rms += std::pow(y(i, 0) - fit.value(t[i])(0), 2);
  rms = std::sqrt(rms / 60);
  EXPECT_GT(rms, 0.05);
  EXPECT_LT(rms, 0.15);
}

}  // namespace
}  // namespace vizir
