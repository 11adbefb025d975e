#include "core/earth/ellipsoid.hpp"

#include <gtest/gtest.h>
#include <random>
#ifdef VIZIR_HAVE_RAPIDCHECK
#include <rapidcheck/gtest.h>
#endif

#include "core/earth/constants.hpp"
#include "core/earth/ray_ellipsoid.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

TEST(Ellipsoid, KnownAxes) {
  EXPECT_NEAR(Ellipsoid::wgs84().b_m(), 6356752.314245, 1e-6);     // WGS-84 (NIMA TR8350.2)
  EXPECT_NEAR(Ellipsoid::krasovsky().b_m(), 6356863.018773, 1e-6);  // a (1 - 1/298.3)
  EXPECT_THROW(Ellipsoid(-1.0, 0.0), InputError);
}

TEST(Ellipsoid, LocalRadii) {
  const Ellipsoid e = Ellipsoid::wgs84();
  EXPECT_NEAR(e.geocentricRadius_m(0.0), e.a_m(), 1e-9);
  EXPECT_NEAR(e.geocentricRadius_m(kPi / 2), e.b_m(), 1e-9);
  // at the equator M = b^2/a, N = a; at the pole M = N = a^2/b
  EXPECT_NEAR(e.gaussianRadius_m(0.0), std::sqrt(e.b_m() * e.b_m() / e.a_m() * e.a_m()), 1e-6);
  EXPECT_NEAR(e.gaussianRadius_m(kPi / 2), e.a_m() * e.a_m() / e.b_m(), 1e-6);
  const double lat = 0.7;
  EXPECT_NEAR(e.geocentricRadius_m(lat), e.toEcef_m({lat, 0.3, 0.0}).norm(), 1e-6);
  EXPECT_NEAR(Ellipsoid(6371000.0, 0.0).gaussianRadius_m(lat), 6371000.0, 1e-6);
}

TEST(Ellipsoid, GeodeticRoundTrip) {
  const Ellipsoid e = Ellipsoid::krasovsky();
  const Geodetic g{0.95, -2.1, 1234.5};
  const Geodetic b = e.toGeodetic(e.toEcef_m(g));
  EXPECT_NEAR(b.lat_rad, g.lat_rad, 1e-14);
  EXPECT_NEAR(b.lon_rad, g.lon_rad, 1e-14);
  EXPECT_NEAR(b.h_m, g.h_m, 1e-8);
}

#ifdef VIZIR_HAVE_RAPIDCHECK
RC_GTEST_PROP(EllipsoidProperty, GeodeticRoundTripAnywhere, ()) {
  const double lat = *rc::gen::inRange(-89999, 90000) * 1e-3 * kDegToRad;
  const double lon = *rc::gen::inRange(-179999, 180000) * 1e-3 * kDegToRad;
  const double h = *rc::gen::inRange(-10000, 2000000) * 1.0;
  const Ellipsoid e = *rc::gen::element(0, 1) == 0 ? Ellipsoid::wgs84() : Ellipsoid::krasovsky();
  const Geodetic b = e.toGeodetic(e.toEcef_m({lat, lon, h}));
  RC_ASSERT(std::abs(b.lat_rad - lat) < 1e-13);
  RC_ASSERT(std::abs(std::remainder(b.lon_rad - lon, 2 * kPi)) < 1e-13);
  RC_ASSERT(std::abs(b.h_m - h) < 1e-7);
}
#endif

class RayTest : public ::testing::TestWithParam<EllipsoidKind> {
 protected:
  Ellipsoid e = Ellipsoid::fromKind(GetParam());
};

TEST_P(RayTest, NadirAtEquatorAndPole) {
  const RayIntersection eq = intersectRay(e, {e.a_m() + 600e3, 0, 0}, {-1, 0, 0});
  EXPECT_EQ(eq.hit, RayHit::Hit);
  EXPECT_NEAR(eq.range_m, 600e3, 1e-6);
  EXPECT_NEAR(eq.point_ecef_m.x(), e.a_m(), 1e-6);
  const RayIntersection pole = intersectRay(e, {0, 0, e.b_m() + 600e3}, {0, 0, -5});
  EXPECT_EQ(pole.hit, RayHit::Hit);
  EXPECT_NEAR(pole.range_m, 600e3, 1e-6);
  EXPECT_NEAR(pole.point_ecef_m.z(), e.b_m(), 1e-6);
  // raised by 1 km
  EXPECT_NEAR(intersectRay(e, {e.a_m() + 600e3, 0, 0}, {-1, 0, 0}, 1000.0).range_m, 599e3, 1e-6);
}

TEST_P(RayTest, AwayMissesAndTangentIsHorizon) {
  const Eigen::Vector3d o(e.a_m() + 600e3, 0, 0);
  EXPECT_EQ(intersectRay(e, o, {1, 0, 0}).hit, RayHit::Miss);
  EXPECT_EQ(intersectRay(e, o, {0, 1, 0}).hit, RayHit::Miss);
  // Tangent in the equatorial plane (a circle of radius a there): the limb direction.
  const double r = o.x(), a = e.a_m();
  const Eigen::Vector3d tangent_point(a * a / r, a * std::sqrt(1 - a * a / (r * r)), 0);
  const RayIntersection h = intersectRay(e, o, tangent_point - o);
  EXPECT_EQ(h.hit, RayHit::Horizon);
  EXPECT_NEAR((h.point_ecef_m - tangent_point).norm(), 0.0, 1.0);
  EXPECT_NEAR(h.range_m, std::sqrt(r * r - a * a), 1.0);
  // Slightly inside the limb: a hit; slightly outside: a miss. Never NaN.
  const Eigen::Vector3d d = (tangent_point - o).normalized();
  const Eigen::Vector3d in = (d + Eigen::Vector3d(-1e-6, -1e-6, 0)).normalized();
  const Eigen::Vector3d out = (d + Eigen::Vector3d(1e-6, 1e-6, 0)).normalized();
  EXPECT_EQ(intersectRay(e, o, in).hit, RayHit::Hit);
  const RayIntersection m = intersectRay(e, o, out);
  EXPECT_EQ(m.hit, RayHit::Miss);
  EXPECT_FALSE(std::isnan(m.range_m));
  EXPECT_THROW(intersectRay(e, Eigen::Vector3d(1e6, 0, 0), d), NoSolutionError);
  EXPECT_THROW(intersectRay(e, o, Eigen::Vector3d::Zero()), InputError);
}

TEST_P(RayTest, RandomRaysLandOnTheSurface) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  int hits = 0;
  double worst = 0, worst_raised = 0, worst_1km = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d o = (e.a_m() + 300e3 + 1000e3 * (u(rng) + 1)) *
                              Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const Eigen::Vector3d d = -o.normalized() + 0.5 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const RayIntersection r = intersectRay(e, o, d);
    if (r.hit != RayHit::Hit) continue;
    ++hits;
    worst = std::max(worst, std::abs(e.toGeodetic(r.point_ecef_m).h_m));
    EXPECT_NEAR((r.point_ecef_m - o).norm(), r.range_m, 1e-6);
    EXPECT_GT((r.point_ecef_m - o).dot(d), 0.0);
    const RayIntersection r10 = intersectRay(e, o, d, 10e3);
    if (r10.hit == RayHit::Hit)
      worst_raised = std::max(worst_raised, std::abs(e.toGeodetic(r10.point_ecef_m).h_m - 10e3));
    const RayIntersection r1 = intersectRay(e, o, d, 1e3);
    if (r1.hit == RayHit::Hit)
      worst_1km = std::max(worst_1km, std::abs(e.toGeodetic(r1.point_ecef_m).h_m - 1e3));
  }
  std::printf("ray hits %d: |h| worst %.3g m; (a+h, b+h) surface at h = 1 km: %.3g m, "
              "10 km: %.3g m\n", hits, worst, worst_1km, worst_raised);
  EXPECT_GT(hits, 500);
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(worst_1km, 2e-3);  // the (a+h, b+h) approximation: ~1.4e-6 h (header)
  EXPECT_LT(worst_raised, 2e-2);
}

INSTANTIATE_TEST_SUITE_P(Ellipsoids, RayTest,
                         ::testing::Values(EllipsoidKind::Wgs84, EllipsoidKind::Krasovsky));

}  // namespace
}  // namespace vizir
