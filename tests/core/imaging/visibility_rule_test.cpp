// The one visibility rule (core/imaging/visibility_rule.hpp) on hand-built geometry: a sphere of
// radius R seen from r = (R + H) x.
#include <gtest/gtest.h>

#include <cmath>

#include "core/imaging/visibility_rule.hpp"

namespace vizir {
namespace {

TEST(VisibilityRule, OffNadirAndHorizon) {
  const double R = 6.4e6, H = 6e5;
  const Eigen::Vector3d r(R + H, 0, 0);
  // The sub-satellite point: straight down, off nadir 0, the sight enters the surface.
  const Eigen::Vector3d down = (Eigen::Vector3d(R, 0, 0) - r).normalized();
  EXPECT_NEAR(offNadirAngle_rad(down, r), 0.0, 1e-12);
  EXPECT_TRUE(sightEntersSurface(down, Eigen::Vector3d::UnitX()));
  // A point at central angle g: off nadir atan2(R sin g, R + H - R cos g), seen while the sight
  // is below its horizon plane, i.e. until g reaches acos(R / (R + H)).
  const double g_limb = std::acos(R / (R + H));
  for (double g : {0.1 * g_limb, 0.6 * g_limb, 0.99 * g_limb, 1.01 * g_limb, 1.5 * g_limb}) {
    const Eigen::Vector3d n(std::cos(g), std::sin(g), 0.0), p = R * n;
    const Eigen::Vector3d sight = (p - r).normalized();
    EXPECT_NEAR(offNadirAngle_rad(sight, r), std::atan2(R * std::sin(g), R + H - R * std::cos(g)), 1e-12) << g;
    EXPECT_EQ(sightEntersSurface(sight, n), g < g_limb) << g;
  }
}

}  // namespace
}  // namespace vizir
