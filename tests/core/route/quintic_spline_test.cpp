// core/route/quintic_spline: through its points, C4 across the knots (values of the derivatives
// on both sides of each interior knot), natural ends (p''' = p'''' = 0), exact on quadratics (the
// natural conditions hold for them, and the spline is unique), and refused input.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/route/quintic_spline.hpp"

namespace vizir {
namespace {

const std::vector<double> kKnots = {0.0, 0.7, 1.1, 2.4, 3.0, 4.6};  // non-uniform

std::vector<Eigen::Vector3d> pointsOf(const std::vector<double>& u, Eigen::Vector3d (*f)(double)) {
  std::vector<Eigen::Vector3d> p;
  for (double x : u) p.push_back(f(x));
  return p;
}
Eigen::Vector3d wiggle(double u) { return {std::sin(2.0 * u), std::exp(0.3 * u), u * u * u - u}; }
Eigen::Vector3d quadratic(double u) { return {1.0 + 2.0 * u - 0.5 * u * u, -3.0 * u, 0.25 * u * u}; }

TEST(QuinticSpline, InterpolatesAndIsC4WithNaturalEnds) {
  const QuinticSpline s(kKnots, pointsOf(kKnots, wiggle));
  for (double u : kKnots) EXPECT_LT((s.value(u) - wiggle(u)).norm(), 1e-12) << u;
  // Continuity: the difference of each derivative across a knot shrinks with the offset as the
  // next derivative allows; the fifth derivative jumps (a quintic's is piecewise constant).
  const double e = 1e-6;
  for (size_t i = 1; i + 1 < kKnots.size(); ++i) {
    const double k = kKnots[i];
    for (int order = 0; order <= 4; ++order) {
      const double jump = (s.derivative(k + e, order) - s.derivative(k - e, order)).norm();
      const double scale = 1.0 + std::max(s.derivative(k - e, order + 1).norm(), s.derivative(k + e, order + 1).norm());
      EXPECT_LT(jump, 4 * e * scale) << "knot " << i << " order " << order;
    }
    EXPECT_GT((s.derivative(k + e, 5) - s.derivative(k - e, 5)).norm(), 1e-3) << "knot " << i;
  }
  for (int order : {3, 4}) {
    EXPECT_LT(s.derivative(kKnots.front(), order).norm(), 1e-9) << order;
    EXPECT_LT(s.derivative(kKnots.back(), order).norm(), 1e-9) << order;
  }
  // Not a trivial curve: the interior third derivative is far from zero.
  EXPECT_GT(s.derivative(2.0, 3).norm(), 0.5);
}

TEST(QuinticSpline, ExactOnQuadratics) {
  const QuinticSpline s(kKnots, pointsOf(kKnots, quadratic));
  for (double u = 0.0; u <= 4.6; u += 0.23) {
    EXPECT_LT((s.value(u) - quadratic(u)).norm(), 1e-11) << u;
    EXPECT_LT((s.derivative(u, 1) - Eigen::Vector3d(2.0 - u, -3.0, 0.5 * u)).norm(), 1e-10) << u;
    EXPECT_LT((s.derivative(u, 2) - Eigen::Vector3d(-1.0, 0.0, 0.5)).norm(), 1e-9) << u;
  }
}

TEST(QuinticSpline, ConvergesToASmoothCurveInTheInterior) {
  // Away from the natural ends the spline approaches the curve quickly as the knots densify.
  auto err = [](int n) {
    std::vector<double> u;
    for (int i = 0; i <= n; ++i) u.push_back(4.0 * i / n);
    const QuinticSpline s(u, pointsOf(u, wiggle));
    double worst = 0.0;
    for (double x = 1.5; x <= 2.5; x += 0.01) worst = std::max(worst, (s.value(x) - wiggle(x)).norm());
    return worst;
  };
  const double e20 = err(20), e40 = err(40);
  std::printf("[ figures ] quintic spline interior error: %.3g (h = 0.2), %.3g (h = 0.1)\n", e20, e40);
  EXPECT_LT(e20, 1e-5);
  EXPECT_GT(e20 / e40, 30.0);  // at least 5th order where the ends do not reach
}

TEST(QuinticSpline, RefusesTooFewPointsAndUnorderedKnots) {
  EXPECT_THROW(QuinticSpline({0.0, 1.0}, {Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()}), std::invalid_argument);
  EXPECT_THROW(QuinticSpline({0.0, 1.0, 1.0}, pointsOf({0.0, 1.0, 1.0}, wiggle)), std::invalid_argument);
  EXPECT_THROW(QuinticSpline({0.0, 2.0, 1.0}, pointsOf({0.0, 2.0, 1.0}, wiggle)), std::invalid_argument);
  EXPECT_THROW(QuinticSpline({0.0, 1.0, 2.0}, pointsOf({0.0, 1.0}, wiggle)), std::invalid_argument);
}

}  // namespace
}  // namespace vizir
