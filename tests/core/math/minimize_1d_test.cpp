// core/math/minimize_1d: Brent's method finds known minima (smooth, non-smooth, at an end of
// the interval) to the tolerance asked, and localMinimum goes downhill to the nearest local
// minimum, not to a deeper one farther away.
#include <gtest/gtest.h>

#include <cmath>

#include "core/math/minimize_1d.hpp"

namespace vizir {
namespace {

TEST(Minimize1d, BrentFindsKnownMinima) {
  int calls = 0;
  const Minimum1d a = brentMinimize([&](double x) { ++calls; return (x - 2.0) * (x - 2.0) + 1.0; }, 0.0, 5.0, 1e-9);
  EXPECT_NEAR(a.x, 2.0, 1e-8);
  EXPECT_NEAR(a.f, 1.0, 1e-15);
  EXPECT_LT(calls, 40);  // parabolic steps help: golden sections alone need 46 to shrink 5 to 1e-9
  const Minimum1d b = brentMinimize([](double x) { return std::cos(x); }, 2.0, 4.5, 1e-10);
  EXPECT_NEAR(b.x, M_PI, 1e-9);
  // Non-smooth: golden sections still converge.
  const Minimum1d c = brentMinimize([](double x) { return std::abs(x - 1.3); }, -4.0, 7.0, 1e-8);
  EXPECT_NEAR(c.x, 1.3, 1e-7);
  // Monotone: the minimum is at the end, within the tolerance.
  const Minimum1d d = brentMinimize([](double x) { return x; }, 0.0, 1.0, 1e-6);
  EXPECT_LT(d.x, 3e-6);
  EXPECT_GE(d.x, 0.0);
}

TEST(Minimize1d, LocalMinimumIsTheNearestDownhill) {
  // cos has minima at +-pi, +-3pi: from 0.5 downhill is +pi, from -0.5 it is -pi.
  auto f = [](double x) { return std::cos(x); };
  EXPECT_NEAR(localMinimum(f, 0.5, 0.1, 10.0, 1e-10).x, M_PI, 1e-8);
  EXPECT_NEAR(localMinimum(f, -0.5, 0.1, 10.0, 1e-10).x, -M_PI, 1e-8);
  // A shallow minimum near x0 wins over a deeper one farther away.
  auto g = [](double x) { return -0.1 * std::exp(-(x - 1.0) * (x - 1.0)) - std::exp(-(x - 6.0) * (x - 6.0)) + 0.001 * x * x; };
  const Minimum1d m = localMinimum(g, 0.0, 0.05, 20.0, 1e-9);
  EXPECT_NEAR(m.x, 1.0, 0.05);
  // Starting at the minimum itself.
  EXPECT_NEAR(localMinimum([](double x) { return (x - 0.2) * (x - 0.2); }, 0.2, 0.5, 5.0, 1e-10).x, 0.2, 1e-8);
}

TEST(Minimize1d, LocalMinimumStopsAtItsSpan) {
  // No minimum within the span: it returns the last point it reached, downhill, not beyond.
  const Minimum1d m = localMinimum([](double x) { return -x; }, 0.0, 0.25, 3.0, 1e-9);
  EXPECT_GE(m.x, 3.0 - 1e-12);
  EXPECT_LE(m.x, 3.25 + 1e-12);
  EXPECT_DOUBLE_EQ(m.f, -m.x);
}

}  // namespace
}  // namespace vizir
