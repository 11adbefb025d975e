// Curvature marks on curve routes: a route bent on a 30 km radius exceeds 000 eq 12's limit
// (~9e-6 1/m for the demo spacecraft from 600 km, a radius of ~110 km) on every span and is
// painted red there, with the caption and the tooltip naming curvature and limit; one on a
// 1000 km radius is within the limit and keeps the route colour; orthodromic routes and curves
// of two points have no marks; the range comes from the computed orbit when there is one.
#include <QImage>
#include <QPainter>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "core/control/error_bounds.hpp"
#include "core/guidance/guidance_environment.hpp"
#include "core/mission/mission_json.hpp"
#include "core/route/route_curvature.hpp"
#include "tests/ui/ui_test_support.hpp"
#include "ui/map/curvature_tip.hpp"
#include "ui/map/map_model.hpp"
#include "ui/map/map_painter.hpp"
#include "ui/map/map_view.hpp"

using namespace vizir;
using namespace vizir::ui;

namespace {

/// Points on a circle of ground radius R (km) about (45 N, 8 E), from 0 to 120 deg, 5 points.
std::vector<LatLonDeg> arc(double radius_km) {
  std::vector<LatLonDeg> pts;
  const double lat0 = 45.0, lon0 = 8.0, d = radius_km / 6371.0 * 180.0 / M_PI;
  for (int k = 0; k < 5; ++k) {
    const double th = k * 30.0 * M_PI / 180.0;
    pts.push_back({lat0 + d * std::sin(th), lon0 + d * std::cos(th) / std::cos(lat0 * M_PI / 180.0)});
  }
  return pts;
}

RouteSpec curveRoute(double radius_km) {
  RouteSpec r;
  r.kind = RouteKind::Curve;
  r.law = LawKind::RouteFollowing;
  r.start_s = 700.0;
  r.duration_s = 60.0;
  r.points_deg = arc(radius_km);
  return r;
}

}  // namespace

class RouteCurvatureMarksTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  Mission demo_;

 private slots:
  void initTestCase() {
    test::isolateSettings(tmp_);
    demo_ = loadMission(QStringLiteral(VIZIR_SOURCE_DIR "/tests/data/valid/demo.json").toStdString());
  }

  void spansAgainstTheLimit() {
    Eigen::Matrix3d J;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) J(i, j) = demo_.spacecraft.inertia_kg_m2[i][j];
    const double limit = routeCurvatureLimit_1_m(6.0, 0.05, 600e3, 1e-3, J);  // no orbit: rho = altitude
    const auto sharp = routeCurvatureMarks(demo_, curveRoute(30.0), arc(30.0), nullptr, 0, 0);
    const auto gentle = routeCurvatureMarks(demo_, curveRoute(1000.0), arc(1000.0), nullptr, 0, 0);
    QVERIFY(sharp && gentle);
    QCOMPARE(sharp->range_m, 600e3);
    QCOMPARE(sharp->limit_1_m, limit);
    QCOMPARE(sharp->spans.size(), size_t(4));
    qInfo("limit %.4g 1/m (radius %.0f km); 30 km arc: spans %.4g %.4g %.4g %.4g 1/m; 1000 km arc: worst %.4g 1/m",
          limit, 1e-3 / limit, sharp->spans[0].max_curvature_1_m, sharp->spans[1].max_curvature_1_m,
          sharp->spans[2].max_curvature_1_m, sharp->spans[3].max_curvature_1_m,
          gentle->spans[gentle->worstSpan()].max_curvature_1_m);
    for (const CurvatureSpan& s : sharp->spans) {
      QVERIFY(s.beyond);
      QVERIFY(std::abs(s.max_curvature_1_m * 30e3 - 1.0) < 0.3);  // about 1 / R
    }
    QVERIFY(sharp->anyBeyond());
    QVERIFY(!gentle->anyBeyond());
    for (const CurvatureSpan& s : gentle->spans) QVERIFY(s.max_curvature_1_m < 0.3 * limit);
    // No marks for orthodromic routes or curves too short for a spline.
    RouteSpec ortho = curveRoute(30.0);
    ortho.kind = RouteKind::Orthodromic;
    QVERIFY(!routeCurvatureMarks(demo_, ortho, arc(30.0), nullptr, 0, 0));
    QVERIFY(!routeCurvatureMarks(demo_, curveRoute(30.0), {arc(30.0)[0], arc(30.0)[1]}, nullptr, 0, 0));
    // With the orbit computed, rho is the spacecraft's radius at the start minus the point's.
    const GuidanceEnvironment env(demo_, 600.0, 800.0);
    const auto withOrbit = routeCurvatureMarks(demo_, curveRoute(30.0), arc(30.0), &env, 600.0, 800.0);
    QVERIFY(withOrbit);
    const double rho = env.at(700.0).ecef.r_m.norm() -
                       Ellipsoid::wgs84().toEcef_m({45.0 * M_PI / 180.0, (8.0 + 30.0 / 6371.0 * 180.0 / M_PI /
                                                                                    std::cos(M_PI / 4)) * M_PI / 180.0, 0.0}).norm();
    qInfo("range from the orbit at t = 700 s: %.1f km", withOrbit->range_m * 1e-3);
    QVERIFY(std::abs(withOrbit->range_m - rho) < 1.0);
  }

  void paintedRedOnlyBeyondTheLimit() {
    Mission m = demo_;
    m.routes = {curveRoute(30.0), curveRoute(1000.0)};
    m.routes[1].points_deg = arc(1000.0);
    for (auto& p : m.routes[1].points_deg) p.lat_deg -= 12.0;  // apart from the first
    MapModel model;
    model.setMission(m);
    QVERIFY(model.curvatureMarks(0) && model.curvatureMarks(0)->anyBeyond());
    QVERIFY(model.curvatureMarks(1) && !model.curvatureMarks(1)->anyBeyond());
    // Each route in a view of its own: its bend across ~300 px of an 800 x 600 map.
    MapView v;
    auto paint = [&](const RouteSpec& r, double degPerPx, const QString& name) {
      v.setSize(QSizeF(800, 600));
      v.fitWorld(8.0);
      v.setCentre(r.points_deg[2].lat_deg, r.points_deg[2].lon_deg);
      v.zoomAt(QPointF(400, 300), degPerPx / v.degPerPx());
      QImage img(800, 600, QImage::Format_RGB32);
      QPainter p(&img);
      paintMap(p, v, model, {false, false, false, false});
      p.end();
      img.save(tmp_.filePath(name));
      if (qEnvironmentVariableIsSet("VIZIR_SAVE_VIEWS")) img.save(name);
      return img;
    };
    // The middle of span i on the spline the guidance follows (the map draws the curve).
    auto mid = [&](const RouteSpec& r, int i) {
      const int k = &r == &m.routes[0] ? 0 : 1;
      const LatLonDeg c = model.curvatureMarks(k)->spans[i].path_deg[kSplinePathSamples / 2];
      return v.toScreen(c.lat_deg, c.lon_deg);
    };
    auto chordMid = [&](const RouteSpec& r, int i) {
      const LatLonDeg a = r.points_deg[i], b = r.points_deg[i + 1];
      return (v.toScreen(a.lat_deg, a.lon_deg) + v.toScreen(b.lat_deg, b.lon_deg)) / 2.0;
    };
    const QImage sharpImg = paint(m.routes[0], 0.001, QStringLiteral("curvature_sharp.png"));
    for (int i = 0; i < 4; ++i) {
      QCOMPARE(sharpImg.pixelColor(mid(m.routes[0], i).toPoint()), kCurvatureBad);
      // Drawn along the spline, not the chord: the chord's middle is off the line where the
      // spline bows away from it by more than the 5 px pen.
      const double bow = QLineF(mid(m.routes[0], i), chordMid(m.routes[0], i)).length();
      if (bow > 6.0) QVERIFY(sharpImg.pixelColor(chordMid(m.routes[0], i).toPoint()) != kCurvatureBad);
    }
    const QString tip = curvatureTip(v, model, mid(m.routes[0], 2));
    const QImage gentleImg = paint(m.routes[1], 0.03, QStringLiteral("curvature_gentle.png"));
    auto near = [](const QImage& img, QPoint c, const QColor& colour) {  // within a pixel
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          if (img.pixelColor(c + QPoint(dx, dy)) == colour) return true;
      return false;
    };
    for (int i = 0; i < 4; ++i) {  // the route colour (its 2 px line), no red
      QVERIFY(near(gentleImg, mid(m.routes[1], i).toPoint(), QColor(255, 210, 40)));
      QVERIFY(!near(gentleImg, mid(m.routes[1], i).toPoint(), kCurvatureBad));
    }
    const QString status = curvatureStatus(model);
    qInfo("caption: %s", qPrintable(status));
    QVERIFY(status.startsWith(QStringLiteral("route 0: curvature 3")));
    qInfo("tooltip: %s", qPrintable(tip));
    QVERIFY(tip.startsWith(QStringLiteral("route 0, points 2-3: curvature")) && tip.endsWith(QStringLiteral("beyond the limit")));
    QVERIFY(!curvatureTip(v, model, mid(m.routes[1], 2)).contains(QStringLiteral("beyond")));
    // Dragging a point into a gentle bend clears the marks at once (the preview).
    model.setPreview(0, arc(1000.0));
    QVERIFY(!model.curvatureMarks(0)->anyBeyond());
    model.clearPreview();
    QVERIFY(model.curvatureMarks(0)->anyBeyond());
  }
};

QTEST_MAIN(RouteCurvatureMarksTest)
#include "route_curvature_marks_test.moc"
