// Pixels of the rendered scene (osmesa, 160x90 unless said): render regression against
// tests/data/render/, and physical checks: the sub-solar point is lit and its antipode dark
// (June solstice, 12:00 UTC), the footprint lies on the route in the sensor view, and the
// satellite model turns between two frames as the attitude does.
#include <QGuiApplication>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <gtest/gtest.h>

#include "core/earth/ellipsoid.hpp"
#include "core/earth/sun.hpp"
#include "core/frames/earth_rotation.hpp"
#include "core/mission/mission_json.hpp"
#include "core/time/time_scales.hpp"
#include "core/time/utc_time.hpp"
#include "tests/render/pixel_probe.hpp"
#include "tests/ui/image_compare.hpp"
#include "ui/render/scene_builder.hpp"
#include "ui/render/scene_renderer.hpp"

namespace vizir::render {
namespace {

using test::Pixel;

struct Demo {
  Mission mission = loadMission(VIZIR_SOURCE_DIR "/resources/missions/demo.json");
  std::shared_ptr<const GuidancePlan> plan = GuidancePlan::compute(mission, {}, {});
  const RouteGuidance& route() const { return plan->routes().at(0); }
  double mid() const { return 0.5 * (route().t0_s + route().t1_s); }
  SceneBuilder builder{mission, plan, route().t0_s - 60.0, route().t1_s + 60.0};
};

const Demo& demo() {
  static const Demo d;
  return d;
}

std::unique_ptr<SceneRenderer>& rendererSlot() {
  static std::unique_ptr<SceneRenderer> r;
  return r;
}

// The renderer must go before the QApplication (a static one crashed at exit).
struct ReleaseRenderer : testing::Environment {
  void TearDown() override { rendererSlot().reset(); }
};
[[maybe_unused]] testing::Environment* const kReleaseRenderer =
    testing::AddGlobalTestEnvironment(new ReleaseRenderer);

SceneRenderer& renderer(QSize size = {160, 90}) {
  auto& r = rendererSlot();
  if (!r) r = std::make_unique<SceneRenderer>(size);
  r->resize(size);
  return *r;
}

QString reference(const char* name) {
  return QStringLiteral(VIZIR_SOURCE_DIR "/tests/data/render/") + QLatin1String(name);
}

// Colour tolerance 40 per channel; at most 1.5 % of the pixels (216 of 14400) beyond it.
void expectLikeReference(const QImage& img, const char* name) {
  const QString msg = ui::test::checkAgainstReference(img, reference(name), 4.0, 0.015);
  EXPECT_TRUE(msg.isEmpty()) << msg.toStdString();
}

TEST(RenderRegression, OrbitAndSensorViewsMatchTheReferences) {
  const SceneState s = demo().builder.at(demo().mid());
  ViewSpec orbit;
  expectLikeReference(renderer().render(s, orbit), "orbit_160x90.png");
  ViewSpec sensor;
  sensor.kind = ViewKind::Sensor;
  expectLikeReference(renderer().render(s, sensor), "sensor_160x90.png");
  // The comparison sees a change: the frame a minute after the route differs from the reference.
  const QImage later = renderer().render(demo().builder.at(demo().route().t1_s + 60.0), orbit);
  QImage ref;
  ASSERT_TRUE(ref.load(reference("orbit_160x90.png")));
  EXPECT_GT(ui::test::compareImages(later, ref, 40).fractionOver, 0.015);
}

TEST(RenderPhysics, SubSolarPointIsLitAndItsAntipodeDark) {
  const JulianDate2 epoch = *utcToJulianDate(*parseUtcIso8601("2026-06-21T12:00:00Z"));
  const MissionClock clock(epoch);
  SceneState s;
  s.R_eci_from_ecef = EarthRotation(clock).R_eci_from_ecef(0.0);
  s.sun_eci = sunDirectionEci(clock.tt(0.0)).normalized();
  const Ellipsoid e = Ellipsoid::wgs84();
  const Eigen::Vector3d sun_ecef = s.R_eci_from_ecef.transpose() * s.sun_eci;
  // Solstice noon at Greenwich: the Sun stands over the Tropic of Cancer near longitude 0
  // (the equation of time, -1.6 min, puts it 0.4 deg east).
  const double lat = std::asin(sun_ecef.z()) * 180 / M_PI;
  const double lon = std::atan2(sun_ecef.y(), sun_ecef.x()) * 180 / M_PI;
  EXPECT_NEAR(lat, 23.44, 0.05);
  EXPECT_NEAR(lon, 0.4, 0.3);
  const Geodetic sub{lat * M_PI / 180, lon * M_PI / 180, 0.0};
  const Geodetic anti{-sub.lat_rad, sub.lon_rad + M_PI, 0.0};
  for (const auto& [g, lit] : {std::pair{sub, true}, std::pair{anti, false}}) {
    const Eigen::Vector3d p_eci = s.toEci(e.toEcef_m(g));
    ViewSpec v;
    v.kind = ViewKind::Free;
    const Eigen::Vector3d eye_eci_m = p_eci.normalized() * 3e7;
    v.free_eye_eci_m = {eye_eci_m.x(), eye_eci_m.y(), eye_eci_m.z()};
    s.sat_r_eci_m = -eye_eci_m;  // the model out of the way, behind the Earth
    const QImage img = renderer().render(s, v);
    const auto px = cameraFor(v, s).project(p_eci, img.width(), img.height());
    ASSERT_TRUE(px);
    const double l = test::meanLuminance(img, *px, 2);
    std::printf("%s point at pixel (%.1f, %.1f): luminance %.1f\n", lit ? "sub-solar" : "antipode",
                px->x(), px->y(), l);
    if (lit) EXPECT_GT(l, 90.0);
    else EXPECT_LT(l, 25.0);
  }
}

TEST(RenderFraming, TheWholeEarthFitsAPortraitFrame) {
  // The field of view spans the narrower side: in a portrait frame (a narrow dock) the Earth,
  // 33.8 deg across from 2.2e7 m, fits the 40 deg field sideways too, and is as wide as
  // project() says. With the field vertical it would overflow both sides (23 deg wide).
  const JulianDate2 epoch = *utcToJulianDate(*parseUtcIso8601("2026-06-21T12:00:00Z"));
  SceneState s;
  s.R_eci_from_ecef = EarthRotation(MissionClock(epoch)).R_eci_from_ecef(0.0);
  ViewSpec v;
  v.kind = ViewKind::Free;
  const Eigen::Vector3d eye_eci_m(2.2e7, 0, 0);
  v.free_eye_eci_m = {eye_eci_m.x(), eye_eci_m.y(), eye_eci_m.z()};
  s.sun_eci = eye_eci_m.normalized();  // the whole face in daylight
  s.sat_r_eci_m = -eye_eci_m;          // the model out of the way, behind the Earth
  const QSize size(90, 160);
  const QImage img = renderer(size).render(s, v);
  const auto ground = [&](int x, int y) {  // ocean or land: not the sky (2, 2, 8), not a grey star
    const QRgb c = img.pixel(x, y);
    return std::max(qGreen(c), qBlue(c)) - qRed(c) > 15;
  };
  for (int x : {0, size.width() - 1}) {
    int n = 0;
    for (int y = 0; y < size.height(); ++y) n += ground(x, y);
    EXPECT_EQ(n, 0) << "column " << x << ": " << n << " pixels of Earth";
  }
  const int mid = size.height() / 2;
  int first = -1, last = -1;
  for (int x = 0; x < size.width(); ++x)
    if (ground(x, mid)) {
      if (first < 0) first = x;
      last = x;
    }
  // The limb's projection, a tangent from the eye: the Earth's half width on the screen.
  const double R = Ellipsoid::wgs84().a_m(), d = eye_eci_m.norm();
  const double sin_a = R / d, cos_a = std::sqrt(1 - sin_a * sin_a);
  const Eigen::Vector3d limb = eye_eci_m + (-cos_a * Eigen::Vector3d::UnitX() + sin_a * Eigen::Vector3d::UnitY()) * d * cos_a;
  const auto px = cameraFor(v, s).project(limb, size.width(), size.height());
  ASSERT_TRUE(px);
  const double half_px = std::abs(px->x() - 0.5 * size.width());
  std::printf("portrait 90x160: Earth from column %d to %d, projected half width %.1f px\n", first,
              last, half_px);
  EXPECT_LT(half_px, 0.5 * size.width() - 2);
  EXPECT_NEAR(0.5 * (last - first + 1), half_px, 2.0);
  renderer().resize({160, 90});
}

TEST(RenderPhysics, FootprintLiesOnTheRouteInTheSensorView) {
  const SceneState s = demo().builder.at(demo().mid());
  ASSERT_FALSE(s.footprints.empty());
  ViewSpec v;
  v.kind = ViewKind::Sensor;
  const QSize size(320, 180);
  const QImage img = renderer(size).render(s, v);
  const CameraSetup cam = cameraFor(v, s);
  // The reference array's footprint (yellow) is drawn where its ground points project.
  int on = 0, total = 0;
  for (const auto& p : s.footprints.front().points_ecef_m) {
    const auto px = cam.project(s.toEci(p), size.width(), size.height());
    ASSERT_TRUE(px);
    ++total;
    on += test::anyNear(img, *px, 2, [](Pixel c) { return c.r > 180 && c.g > 180 && c.b < 120; });
  }
  EXPECT_GE(on, total * 3 / 4) << on << " of " << total << " footprint points drawn";
  // The yellow pixels' centre lies on the projected route (cyan): within 4 pixels of it.
  const Eigen::Vector2d centre =
      test::centroid(img, [](Pixel c) { return c.r > 180 && c.g > 180 && c.b < 120; });
  double nearest = 1e9;
  for (const auto& p : s.routes.front().points_ecef_m)
    if (auto px = cam.project(s.toEci(p), size.width(), size.height()))
      nearest = std::min(nearest, (*px - centre).norm());
  std::printf("footprint centre (%.1f, %.1f), %.2f px from the route\n", centre.x(), centre.y(),
              nearest);
  EXPECT_LT(nearest, 4.0);
  renderer().resize({160, 90});
}

TEST(RenderPhysics, SatelliteTurnsAsTheAttitude) {
  // The route's start (guided) and 60 s after its end (nadir): the boresight turns.
  const SceneState a = demo().builder.at(demo().route().t0_s + 1.0);
  SceneState b = demo().builder.at(demo().route().t1_s + 60.0);
  const double turn = std::acos(std::clamp(a.boresightEci().dot(b.boresightEci()), -1.0, 1.0));
  std::printf("boresight turn between the frames: %.2f deg\n", turn * 180 / M_PI);
  ASSERT_GT(turn, 3 * M_PI / 180);
  b.sat_r_eci_m = a.sat_r_eci_m;  // same place, same chase camera: only the attitude differs
  b.sat_v_eci_m_s = a.sat_v_eci_m_s;
  ViewSpec v;
  v.kind = ViewKind::Chase;
  v.distance_m = 2.5e6;
  v.satellite_scale_m = 6e5;
  const QSize size(320, 180);
  // The red boresight (and the line of sight along it) seen from the same chase camera: its
  // pixels' centre moves the way the projected boresight tip does.
  const auto red = [](Pixel c) { return c.r > 150 && c.r > c.g + 60 && c.r > c.b + 60; };
  std::vector<Eigen::Vector2d> tips, reds;
  for (const SceneState* s : {&a, static_cast<const SceneState*>(&b)}) {
    const QImage img = renderer(size).render(*s, v);
    const Eigen::Matrix3d R = s->q_cam_from_eci.conjugate().toRotationMatrix();
    const Eigen::Vector3d tip = s->sat_r_eci_m + R * Eigen::Vector3d(0, 0, 1.6) * v.satellite_scale_m;
    const auto px = cameraFor(v, *s).project(tip, size.width(), size.height());
    ASSERT_TRUE(px);
    tips.push_back(*px);
    reds.push_back(test::centroid(img, red));
    ASSERT_GE(reds.back().x(), 0.0) << "no red boresight drawn";
  }
  const Eigen::Vector2d dt = tips[1] - tips[0], dr = reds[1] - reds[0];
  const double cosang = dt.dot(dr) / (dt.norm() * dr.norm());
  std::printf("boresight tip moved %.1f px, red pixels' centre %.1f px, cos angle %.3f\n",
              dt.norm(), dr.norm(), cosang);
  EXPECT_GT(dt.norm(), 3.0);
  EXPECT_GT(dr.norm(), 2.0);
  EXPECT_GT(cosang, 0.7);
  renderer().resize({160, 90});
}

}  // namespace
}  // namespace vizir::render
