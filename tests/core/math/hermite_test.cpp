// core/math/hermite: exact on the polynomials of its degree (quintic: degree 5 from p, p', p'';
// cubic: degree 3 from p, p'), and the error orders of its header (h^6 and h^4) measured by
// halving the interval on a function that is not a polynomial.
#include <gtest/gtest.h>

#include <cmath>

#include "core/math/hermite.hpp"

namespace vizir {
namespace {

// A vector polynomial of degree `deg` with fixed, unrelated coefficients, and its derivatives.
struct Poly {
  int deg;
  double c[3][6] = {{0.3, -1.2, 0.7, 2.1, -0.4, 0.9}, {-2.0, 0.5, 1.5, -0.8, 0.25, -0.6},
                    {1.1, 0.0, -0.3, 0.6, 1.4, 0.2}};
  Eigen::Vector3d d(double t, int order) const {
    Eigen::Vector3d out;
    for (int j = 0; j < 3; ++j) {
      double s = 0.0;
      for (int k = order; k <= deg; ++k) {
        double f = 1.0;
        for (int m = 0; m < order; ++m) f *= double(k - m);
        s += c[j][k] * f * std::pow(t, k - order);
      }
      out(j) = s;
    }
    return out;
  }
};

TEST(Hermite, QuinticIsExactOnDegreeFive) {
  const Poly p{5};
  const double t0 = 0.7, h = 1.9;
  for (double s : {0.0, 0.13, 0.95, 1.4, h}) {
    const Hermite3d q = quinticHermite(p.d(t0, 0), p.d(t0, 1), p.d(t0, 2), p.d(t0 + h, 0),
                                       p.d(t0 + h, 1), p.d(t0 + h, 2), h, s);
    EXPECT_LT((q.p - p.d(t0 + s, 0)).norm(), 1e-12) << s;
    EXPECT_LT((q.dp - p.d(t0 + s, 1)).norm(), 1e-11) << s;
    EXPECT_LT((q.ddp - p.d(t0 + s, 2)).norm(), 1e-10) << s;
  }
}

TEST(Hermite, CubicIsExactOnDegreeThree) {
  const Poly p{3};
  const double t0 = -0.4, h = 0.8;
  for (double s : {0.0, 0.2, 0.5, h}) {
    const Hermite3d q = cubicHermite(p.d(t0, 0), p.d(t0, 1), p.d(t0 + h, 0), p.d(t0 + h, 1), h, s);
    EXPECT_LT((q.p - p.d(t0 + s, 0)).norm(), 1e-13) << s;
    EXPECT_LT((q.dp - p.d(t0 + s, 1)).norm(), 1e-12) << s;
    EXPECT_LT((q.ddp - p.d(t0 + s, 2)).norm(), 1e-11) << s;
  }
  // Degree 4 is beyond it: the cubic misses, so the exactness above is not vacuous.
  const Poly p4{4};
  const Hermite3d q = cubicHermite(p4.d(t0, 0), p4.d(t0, 1), p4.d(t0 + h, 0), p4.d(t0 + h, 1), h, 0.5 * h);
  EXPECT_GT((q.p - p4.d(t0 + 0.5 * h, 0)).norm(), 1e-4);
}

// Largest error of the value over the interval for f = (sin, cos, exp) sampled at [1, 1 + h].
double maxError(bool quintic, double h) {
  auto f = [](double t, int order) {
    const double s[4] = {std::sin(t), std::cos(t), -std::sin(t), -std::cos(t)};
    return Eigen::Vector3d(s[order % 4], s[(order + 1) % 4], std::exp(t));
  };
  const double t0 = 1.0;
  double worst = 0.0;
  for (int k = 0; k <= 40; ++k) {
    const double s = h * k / 40.0;
    const Hermite3d q = quintic ? quinticHermite(f(t0, 0), f(t0, 1), f(t0, 2), f(t0 + h, 0),
                                                 f(t0 + h, 1), f(t0 + h, 2), h, s)
                                : cubicHermite(f(t0, 0), f(t0, 1), f(t0 + h, 0), f(t0 + h, 1), h, s);
    worst = std::max(worst, (q.p - f(t0 + s, 0)).norm());
  }
  return worst;
}

TEST(Hermite, ErrorOrdersAreSixAndFour) {
  // Halving h divides the error by 2^6 = 64 (quintic) and 2^4 = 16 (cubic) asymptotically.
  const double q1 = maxError(true, 0.4), q2 = maxError(true, 0.2);
  const double c1 = maxError(false, 0.4), c2 = maxError(false, 0.2);
  std::printf("[ figures ] hermite error ratio on halving h: quintic %.1f, cubic %.1f\n", q1 / q2, c1 / c2);
  EXPECT_NEAR(std::log2(q1 / q2), 6.0, 0.3);
  EXPECT_NEAR(std::log2(c1 / c2), 4.0, 0.3);
}

}  // namespace
}  // namespace vizir
