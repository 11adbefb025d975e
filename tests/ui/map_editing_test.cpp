// Route design on the real map widget with real mouse and key events: three clicks draw a
// three-point orthodromic route, undo and redo step through it, a drag moves a point, Delete
// removes one, a drawn two-point route computes, a computation is cancelled from the status
// bar, save and reload give an identical file, and a crash is recovered from the autosave.
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QToolButton>
#include <QtTest>
#include <cmath>
#include <memory>

#include "core/mission/mission_json.hpp"
#include "tests/ui/ui_test_support.hpp"
#include "ui/document/autosaver.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/document/replace_mission_command.hpp"
#include "ui/main_window/main_window.hpp"
#include "ui/map/map_model.hpp"
#include "ui/map/map_route_editor.hpp"
#include "ui/map/map_widget.hpp"
#include "ui/panels/route_panel.hpp"
#include "ui/timeline/time_source.hpp"
#include "ui/worker/compute_controller.hpp"

using namespace vizir;
using namespace vizir::ui;

namespace {

QPoint at(MapWidget* map, double lat, double lon) {
  return map->view().toScreen(lat, lon).toPoint();
}

/// A click lands on a whole pixel: the point is where the pixel is, within one pixel's degrees.
bool near(const LatLonDeg& p, double lat, double lon, const MapWidget* map) {
  const double tol = 1.01 * map->view().degPerPx();
  return std::abs(p.lat_deg - lat) <= tol && std::abs(p.lon_deg - lon) <= tol;
}

}  // namespace

class MapEditingTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  test::RecordingPrompts::Log log_;

  std::unique_ptr<MainWindow> makeWindow(bool autosave = false) {
    MainWindowOptions o;
    o.persistLayout = false;
    o.autosave = autosave;
    o.recoveryDir = tmp_.filePath("recovery");
    auto w = std::make_unique<MainWindow>(o);
    log_ = {};
    w->setPrompts(std::make_unique<test::RecordingPrompts>(&log_));
    w->resize(1280, 800);
    w->show();
    if (!QTest::qWaitForWindowExposed(w.get())) return nullptr;
    return w;
  }

  /// The demo mission without its orthodromic route, as the document's (unmodified) file.
  QString demoWithoutOrthodromic() {
    Mission m = loadMission(test::demoMissionPath().toStdString());
    m.routes.erase(m.routes.begin() + 1);
    const QString p = tmp_.filePath("two_tracks.json");
    test::writeMission(m, p);
    return p;
  }

 private slots:
  void initTestCase() { test::isolateSettings(tmp_); }

  void threeClicksDrawAThreePointRouteUndoRedo() {
    auto w = makeWindow();
    QVERIFY(w);
    w->computation()->setAutoCompute(false);
    MapWidget* map = w->mapWidget();
    w->drawAction(static_cast<int>(RouteKind::Orthodromic))->trigger();
    QCOMPARE(w->routeEditor()->drawKind(), std::optional<RouteKind>(RouteKind::Orthodromic));
    const double pts[3][2] = {{45.0, 10.0}, {47.0, 12.0}, {49.0, 15.0}};
    for (const auto& p : pts) QTest::mouseClick(map, Qt::LeftButton, {}, at(map, p[0], p[1]));
    QTest::keyClick(map, Qt::Key_Return);
    QCOMPARE(w->routeEditor()->drawingRoute(), -1);
    const Mission& m = w->document()->mission();
    QCOMPARE(m.routes.size(), size_t(1));
    QCOMPARE(m.routes[0].kind, RouteKind::Orthodromic);
    QCOMPARE(m.routes[0].law, LawKind::RouteFollowing);
    QCOMPARE(m.routes[0].points_deg.size(), size_t(3));
    for (int i = 0; i < 3; ++i) QVERIFY(near(m.routes[0].points_deg[i], pts[i][0], pts[i][1], map));
    QVERIFY(w->isWindowModified());
    QCOMPARE(w->mapModel()->selectedRoute(), 0);
    QCOMPARE(w->routePanel()->route(), 0);

    QUndoStack* undo = w->document()->undoStack();
    QCOMPARE(undo->count(), 3);  // add route, add point, add point
    undo->undo();
    QCOMPARE(w->document()->mission().routes[0].points_deg.size(), size_t(2));
    undo->undo();
    undo->undo();
    QVERIFY(w->document()->mission().routes.empty());
    QVERIFY(!w->document()->isModified());
    undo->redo();
    undo->redo();
    undo->redo();
    QCOMPARE(w->document()->mission().routes[0].points_deg.size(), size_t(3));
    QVERIFY(near(w->document()->mission().routes[0].points_deg[2], 49.0, 15.0, map));

    // Select tool: drag point 1 to a new place; one command, made on release.
    w->drawAction(std::nullopt)->trigger();
    const QPoint from = at(map, w->document()->mission().routes[0].points_deg[1].lat_deg,
                           w->document()->mission().routes[0].points_deg[1].lon_deg);
    const QPoint to = at(map, 40.0, 20.0);
    QTest::mousePress(map, Qt::LeftButton, {}, from);
    QTest::mouseMove(map, (from + to) / 2);
    QTest::mouseMove(map, to);
    QCOMPARE(undo->count(), 3);  // the drag is only a preview until the release
    QTest::mouseRelease(map, Qt::LeftButton, {}, to);
    QCOMPARE(undo->count(), 4);
    QVERIFY(near(w->document()->mission().routes[0].points_deg[1], 40.0, 20.0, map));
    QCOMPARE(w->mapModel()->selectedPoint(), 1);
    undo->undo();
    QVERIFY(near(w->document()->mission().routes[0].points_deg[1], 47.0, 12.0, map));
    undo->redo();

    // Delete removes the selected point.
    map->setFocus();
    QTest::keyClick(map, Qt::Key_Delete);
    QCOMPARE(w->document()->mission().routes[0].points_deg.size(), size_t(2));
    QVERIFY(near(w->document()->mission().routes[0].points_deg[1], 49.0, 15.0, map));
    undo->undo();
    QCOMPARE(w->document()->mission().routes[0].points_deg.size(), size_t(3));
  }

  void panAndZoomKeepThePointUnderTheCursor() {
    auto w = makeWindow();
    QVERIFY(w);
    MapWidget* map = w->mapWidget();
    const QPoint c(300, 200);
    const GeoDeg before = map->view().toGeo(c);
    const double dpp = map->view().degPerPx();
    QWheelEvent wheel(QPointF(c), map->mapToGlobal(QPointF(c)), QPoint(), QPoint(0, 240),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(map, &wheel);
    QCOMPARE(map->view().degPerPx(), dpp * 0.64);
    const GeoDeg after = map->view().toGeo(c);
    QVERIFY(std::abs(after.lat_deg - before.lat_deg) < 1e-9);
    QVERIFY(std::abs(after.lon_deg - before.lon_deg) < 1e-9);
    // Dragging empty ground pans: the ground under the press follows the cursor.
    QTest::mousePress(map, Qt::LeftButton, {}, c);
    QTest::mouseMove(map, c + QPoint(100, 0));
    QTest::mouseRelease(map, Qt::LeftButton, {}, c + QPoint(100, 0));
    const GeoDeg moved = map->view().toGeo(c + QPoint(100, 0));
    QVERIFY(std::abs(moved.lon_deg - before.lon_deg) < 1e-9);
    // The cursor's position is in the status bar.
    QTest::mouseMove(map, c);
    auto* label = w->findChild<QLabel*>(QStringLiteral("cursorLabel"));
    QVERIFY(label->text().startsWith(QStringLiteral("lat ")));
    QVERIFY(label->text().contains(QString::number(map->view().toGeo(c).lat_deg, 'f', 4)));
  }

  void drawnTwoPointRouteComputes() {
    auto w = makeWindow();
    QVERIFY(w);
    QVERIFY(w->openFile(demoWithoutOrthodromic()));
    w->computeNow();  // the ground track the user draws beside
    MapWidget* map = w->mapWidget();
    w->setMissionTime(300.0);  // the start comes from where the route is drawn, not the time
    w->drawAction(static_cast<int>(RouteKind::Orthodromic))->trigger();
    QSignalSpy results(w->computation(), &ComputeController::resultChanged);
    QTest::mouseClick(map, Qt::LeftButton, {}, at(map, 43.5, 8.4));
    QTest::mouseClick(map, Qt::LeftButton, {}, at(map, 47.4, 7.3));
    QTest::keyClick(map, Qt::Key_Return);
    // Added at the end of the list (index 2: routes in any order); its start in the pass where it
    // was drawn, between the tracks at 535-615 s and 900-980 s (route_start.hpp).
    const RouteSpec& r = w->document()->mission().routes.at(2);
    QCOMPARE(r.kind, RouteKind::Orthodromic);
    QVERIFY2(r.start_s > 615.0 && r.start_s < 900.0, qPrintable(QString::number(r.start_s)));
    QCOMPARE(r.points_deg.size(), size_t(2));
    // The edits trigger the (debounced) computation by themselves.
    QVERIFY(results.wait(60000));
    while (w->computation()->isBusy() || w->computation()->result()->mission.routes.size() != 3)
      QVERIFY(results.wait(60000));
    const ComputeResultPtr res = w->computation()->result();
    for (const RouteOutcome& o : res->routes) QVERIFY2(o.error.empty(), o.error.c_str());
    QVERIFY(res->routes[2].guidance);
    QVERIFY(res->routes[2].ground.at(0).trace.size() > 10);
    QCOMPARE(w->mapModel()->result(), res);
    // The footprint is on the map while the route is imaged.
    w->setMissionTime(res->routes[2].t0_s + 5.0);
    QCOMPARE(w->mapModel()->activeRoute(), 2);
    QCOMPARE(w->mapModel()->footprint().size(), size_t(3));
    QVERIFY(w->mapModel()->subSolar().has_value());
  }

  void cancelFromTheStatusBar() {
    auto w = makeWindow();
    QVERIFY(w);
    Mission m = loadMission(test::demoMissionPath().toStdString());
    for (int k = 0; k < 6; ++k) {
      RouteSpec r = m.routes[0];
      r.start_s = 1000.0 + 400.0 * k;
      r.duration_s = 390.0;
      m.routes.push_back(r);
    }
    w->computation()->setAutoCompute(false);
    w->document()->undoStack()->push(new ReplaceMissionCommand(w->document(), m, QStringLiteral("long")));
    auto* cancel = w->findChild<QToolButton*>(QStringLiteral("cancelComputeButton"));
    auto* bar = w->findChild<QProgressBar*>(QStringLiteral("computeProgress"));
    QVERIFY(cancel && bar);
    QVERIFY(!cancel->isVisible());
    // Cancel with the button at the first progress report (the computation is under way).
    bool clicked = false;
    connect(w->computation(), &ComputeController::progressed, this, [&] {
      if (clicked) return;
      clicked = true;
      QTest::mouseClick(cancel, Qt::LeftButton);
    });
    QTest::keyClick(w.get(), Qt::Key_F5);
    QVERIFY(w->computation()->isBusy());
    QVERIFY(cancel->isVisible() && bar->isVisible());
    QTRY_VERIFY_WITH_TIMEOUT(clicked, 60000);
    QTRY_VERIFY_WITH_TIMEOUT(!w->computation()->isBusy(), 30000);
    QVERIFY(!cancel->isVisible());
    QVERIFY(!w->computation()->result());
    QVERIFY(w->messages()->toPlainText().contains(QStringLiteral("Computation cancelled")));
  }

  void saveAndReloadGiveAnIdenticalFile() {
    auto w = makeWindow();
    QVERIFY(w);
    QVERIFY(w->openFile(demoWithoutOrthodromic()));
    MapWidget* map = w->mapWidget();
    w->drawAction(static_cast<int>(RouteKind::Area))->trigger();
    for (const auto& p : {QPointF(10, 10), QPointF(12, 10), QPointF(11, 13)})
      QTest::mouseClick(map, Qt::LeftButton, {}, at(map, p.x(), p.y()));
    QTest::keyClick(map, Qt::Key_Return);
    const QString a = tmp_.filePath("saved_a.json"), b = tmp_.filePath("saved_b.json");
    QVERIFY(w->saveTo(a));
    QVERIFY(!w->isWindowModified());
    auto w2 = makeWindow();
    QVERIFY(w2->openFile(a));
    int areas = 0;
    for (const RouteSpec& r : w2->document()->mission().routes)
      if (r.kind == RouteKind::Area) areas += r.polygon_deg.size() == 3;
    QCOMPARE(areas, 1);
    QVERIFY(w2->saveTo(b));
    QCOMPARE(test::readAll(b), test::readAll(a));
  }

  void recoversFromASimulatedCrash() {
    const QString p = demoWithoutOrthodromic();
    QString recovery;
    {
      auto w = makeWindow(true);
      QVERIFY(w);
      QVERIFY(w->openFile(p));
      w->drawAction(static_cast<int>(RouteKind::Stereo))->trigger();
      QTest::mouseClick(w->mapWidget(), Qt::LeftButton, {}, at(w->mapWidget(), 30.0, 40.0));
      QVERIFY(w->autosaver()->autosaveNow());
      recovery = w->autosaver()->currentRecoveryPath();
      // The crash: the window goes without closeEvent, so the recovery file stays.
    }
    QVERIFY(QFile::exists(recovery));
    auto w = makeWindow(true);
    QVERIFY(w->openFile(p));
    QCOMPARE(log_.recoveryOffers, 1);
    const Mission& m = w->document()->mission();
    QCOMPARE(m.routes.size(), size_t(3));
    int stereo = -1;
    for (size_t k = 0; k < m.routes.size(); ++k)
      if (m.routes[k].kind == RouteKind::Stereo) stereo = static_cast<int>(k);
    QVERIFY(stereo >= 0);
    QVERIFY(near(m.routes[stereo].target_deg, 30.0, 40.0, w->mapWidget()));
    QVERIFY(w->document()->isModified());
  }

  void routePanelEditsAreUndoableAndValidated() {
    auto w = makeWindow();
    QVERIFY(w);
    w->computation()->setAutoCompute(false);
    QVERIFY(w->openFile(demoWithoutOrthodromic()));
    w->mapModel()->select(0);
    RoutePanel* panel = w->routePanel();
    QCOMPARE(panel->route(), 0);
    QStringList laws;
    for (int i = 0; i < panel->lawBox()->count(); ++i) laws << panel->lawBox()->itemText(i);
    QCOMPARE(laws, (QStringList{"zero_pitch", "alignment", "optimal"}));
    panel->startBox()->setValue(900.0);  // overlaps route 1 (900 s .. 980 s)
    QCOMPARE(w->document()->mission().routes[0].start_s, 900.0);
    QVERIFY(panel->problemsLabel()->text().contains(QStringLiteral("/routes/")));
    QVERIFY(!panel->problemsLabel()->text().isEmpty());
    w->document()->undoStack()->undo();
    QCOMPARE(w->document()->mission().routes[0].start_s, 535.0);
    QCOMPARE(panel->startBox()->value(), 535.0);
    QVERIFY(panel->problemsLabel()->text().isEmpty());
  }
};

QTEST_MAIN(MapEditingTest)
#include "map_editing_test.moc"
