// Visibility while editing: the geometry of route_visibility.hpp on the demo's orbit (the
// sub-satellite point is at nadir; the orthodromic route is seen while it is imaged; the other
// side of the Earth never is; window ends are where the state changes), snapping, and on the
// real map with real clicks: a new route drawn at a time when its point is not seen starts in
// the nearest window, the ground track shows the window, the route is coloured by off-nadir.
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <memory>

#include "core/mission/mission_json.hpp"
#include "tests/ui/ui_test_support.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/document/route_points.hpp"
#include "ui/main_window/main_window.hpp"
#include "ui/map/map_model.hpp"
#include "ui/map/map_painter.hpp"
#include "ui/map/map_route_editor.hpp"
#include "ui/map/map_widget.hpp"
#include "core/planning/route_visibility.hpp"
#include "ui/worker/compute_controller.hpp"

using namespace vizir;
using namespace vizir::ui;

class RouteVisibilityTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  test::RecordingPrompts::Log log_;
  ComputeResultPtr demo_;

 private slots:
  void initTestCase() {
    test::isolateSettings(tmp_);
    demo_ = test::computeDemo();
    QVERIFY(demo_->errors.empty());
  }

  void geometryOnTheDemoOrbit() {
    const GuidanceEnvironment& env = *demo_->environment;
    const SpacecraftSample sc = env.at(740.0);
    const Geodetic sub = env.ellipsoid().toGeodetic(sc.ecef.r_m);
    const LatLonDeg nadir{sub.lat_rad * 180 / M_PI, sub.lon_rad * 180 / M_PI};
    const PointLook l = lookAt(sc, env.ellipsoid(), nadir, 0.0);
    QVERIFY(l.above_horizon);
    qInfo("geodetic sub-satellite point seen %.4f deg off geocentric nadir", l.off_nadir_deg);
    QVERIFY(l.off_nadir_deg < 0.2);  // geodetic vs geocentric vertical
    // The orthodromic route is seen all the while it is imaged, within the guidance's angles.
    const std::vector<LatLonDeg> route = demo_->mission.routes[1].points_deg;
    const double limit = demo_->mission.spacecraft.max_off_nadir_deg;
    const auto w = visibilityWindows(env, route, 0.0, limit, demo_->span_t0_s, demo_->span_t1_s);
    QCOMPARE(w.size(), size_t(1));
    qInfo("orthodromic route seen from %.2f to %.2f s (imaged 700..780 s, span %.0f..%.0f s)", w[0].t0_s, w[0].t1_s,
          demo_->span_t0_s, demo_->span_t1_s);
    QVERIFY(w[0].t0_s < 700.0 && w[0].t1_s > 780.0);
    for (const double t : {w[0].t0_s, w[0].t1_s}) {
      if (t <= demo_->span_t0_s || t >= demo_->span_t1_s) continue;
      QVERIFY(routeSeenAt(env, route, 0.0, limit, t));
      QVERIFY(!routeSeenAt(env, route, 0.0, limit, t == w[0].t0_s ? t - 0.1 : t + 0.1));
    }
    const double worst = std::max(minOffNadirDeg(env, route[0], 0.0, 700, 780), minOffNadirDeg(env, route[1], 0.0, 700, 780));
    double guided = 0.0;
    for (const RouteGround& g : demo_->routes[1].ground)
      for (double a : g.off_nadir_deg) guided = std::max(guided, a);
    qInfo("closest approach off-nadir of the route's ends %.2f deg; guidance up to %.2f deg", worst, guided);
    QVERIFY(worst <= guided + 0.5);
    // The other side of the Earth: never seen.
    QVERIFY(visibilityWindows(env, {{-43.5, -172.0}}, 0.0, limit, demo_->span_t0_s, demo_->span_t1_s).empty());
  }

  void snapping() {
    const std::vector<TimeWindow> w{{10.0, 20.0}, {50.0, 60.0}};
    QCOMPARE(*snapIntoWindows(w, 15.0), 15.0);
    QCOMPARE(*snapIntoWindows(w, 30.0), 20.0);
    QCOMPARE(*snapIntoWindows(w, 40.0), 50.0);
    QCOMPARE(*snapIntoWindows(w, 99.0), 60.0);
    QVERIFY(!snapIntoWindows({}, 5.0));
    QCOMPARE(offNadirColour(10.0, 60.0), QColor(60, 200, 80));
    QCOMPARE(offNadirColour(55.0, 60.0), QColor(240, 170, 30));
    QCOMPARE(offNadirColour(61.0, 60.0), QColor(230, 40, 40));
  }

  void newRouteSnapsOnTheMapAndShowsItsWindow() {
    MainWindowOptions o;
    o.persistLayout = false;
    o.autosave = false;
    MainWindow w(o);
    w.setPrompts(std::make_unique<test::RecordingPrompts>(&log_));
    QVERIFY(w.openFile(test::demoMissionPath()));
    w.computation()->setAutoCompute(false);
    w.computeNow();
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    MapWidget* map = w.mapWidget();
    map->view().fitWorld();
    w.setMissionTime(300.0);  // long before the orthodromic route: its place is not seen yet
    const LatLonDeg p{45.0, 8.0};
    const GuidanceEnvironment& env = *w.computation()->result()->environment;
    const double limit = w.document()->mission().spacecraft.max_off_nadir_deg;
    QVERIFY(!routeSeenAt(env, {p}, 0.0, limit, 300.0));
    w.drawAction(static_cast<int>(RouteKind::Orthodromic))->trigger();
    QTest::mouseClick(map, Qt::LeftButton, {}, map->view().toScreen(p.lat_deg, p.lon_deg).toPoint());
    QTest::mouseClick(map, Qt::LeftButton, {}, map->view().toScreen(p.lat_deg + 8.0, p.lon_deg - 4.0).toPoint());
    QTest::keyClick(map, Qt::Key_Return);
    const Mission& m = w.document()->mission();
    QCOMPARE(m.routes.size(), size_t(4));
    const int k = w.mapModel()->selectedRoute();  // the new route, at the end of the list
    QVERIFY(k >= 0);
    const RouteSpec& added = m.routes[k];
    const std::vector<LatLonDeg> pts = routePoints(added);
    QCOMPARE(pts.size(), size_t(2));
    const auto windows = visibilityWindows(env, {pts[0]}, 0.0, limit, w.computation()->result()->span_t0_s,
                                           w.computation()->result()->span_t1_s);
    QVERIFY(!windows.empty());
    qInfo("new route at 300 s snapped to %.0f s (window %.2f..%.2f s)", added.start_s, windows[0].t0_s,
          windows[0].t1_s);
    // A drawn route's start is in the window of the pass where it was drawn in which the whole
    // route (both points) is seen (core/planning/route_start.hpp), not at the timeline's time.
    const auto both = visibilityWindows(env, pts, 0.0, limit, w.computation()->result()->span_t0_s,
                                        w.computation()->result()->span_t1_s);
    QVERIFY(!both.empty());
    QVERIFY(added.start_s >= both[0].t0_s && added.start_s <= both[0].t1_s);
    QVERIFY(routeSeenAt(env, pts, 0.0, limit, added.start_s + 1.0));
    // The model shows the selected route's window and grades its point.
    const MapModel::Visibility& vis = w.mapModel()->visibility();
    QCOMPARE(vis.route, k);
    QVERIFY(!vis.windows.empty());
    QCOMPARE(vis.point_off_nadir_deg.size(), size_t(2));
    QApplication::processEvents();
    const QImage img = map->grab().toImage();
    if (qEnvironmentVariableIsSet("VIZIR_SAVE_VIEWS")) img.save(QStringLiteral("map_visibility.png"));
    // The segment's colour is its worse end's grade.
    const QColor grade = offNadirColour(std::max(vis.point_off_nadir_deg[0], vis.point_off_nadir_deg[1]), limit);
    const QPointF a = map->view().toScreen(pts[0].lat_deg, pts[0].lon_deg);
    const QPointF b = map->view().toScreen(pts[1].lat_deg, pts[1].lon_deg);
    const QPoint mid = ((a + b) / 2).toPoint();
    bool graded = false;
    for (int dx = -2; dx <= 2; ++dx)
      for (int dy = -2; dy <= 2; ++dy) graded |= img.pixelColor(mid + QPoint(dx, dy)) == grade;
    qInfo("new route's ends: %.2f and %.2f deg off nadir at best during its span", vis.point_off_nadir_deg[0],
          vis.point_off_nadir_deg[1]);
    QVERIFY(graded);
  }
};

QTEST_MAIN(RouteVisibilityTest)
#include "route_visibility_test.moc"
