// The one ellipsoid normal (core/earth/ellipsoid_normal.hpp) against an independent form: the
// gradient of the surface x^2/a^2 + y^2/a^2 + z^2/b^2 = 1 at the point, normalised.
#include <gtest/gtest.h>

#include "core/earth/ellipsoid.hpp"
#include "core/earth/ellipsoid_normal.hpp"

namespace vizir {
namespace {

TEST(EllipsoidNormal, IsTheSurfaceGradient) {
  for (const Ellipsoid& e : {Ellipsoid::wgs84(), Ellipsoid::krasovsky()}) {
    for (double lat : {-1.4, -0.6, 0.0, 0.3, 1.2})
      for (double lon : {-3.0, -0.5, 0.0, 1.0, 2.5}) {
        const Eigen::Vector3d p = e.toEcef_m({lat, lon, 0.0});
        const double a2 = e.a_m() * e.a_m(), b2 = e.b_m() * e.b_m();
        const Eigen::Vector3d grad = Eigen::Vector3d(p.x() / a2, p.y() / a2, p.z() / b2).normalized();
        EXPECT_LT((ellipsoidNormalEcef(lat, lon) - grad).norm(), 1e-12) << lat << " " << lon;
        // At a height h the point is the surface point moved along it.
        const Eigen::Vector3d q = e.toEcef_m({lat, lon, 1234.5});
        EXPECT_LT(((q - p) / 1234.5 - ellipsoidNormalEcef(lat, lon)).norm(), 1e-9);
      }
  }
}

}  // namespace
}  // namespace vizir
