// A planner's day driven as a user would: on the demo orbit with no route yet, three
// orthodromic routes are drawn beside the ground track out of time order (clicks on the map,
// Enter); each lands in the visibility window of the pass where it was drawn and is computed
// (core/planning/route_start.hpp); a fourth, drawn where no pass sees it, is marked (its error
// in the result, the route table and the route panel) while the three stay computed and the
// ground track stays; undo restores each step; the window's export
// (core/planning/plan_output.hpp's writeMissionFiles, what `vizir --export` calls) equals the
// files of `vizir-cli guidance` and `vizir-cli simulate --step 0.5 --keep-going`.
#include <QLabel>
#include <QProcess>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QtTest>
#include <cmath>
#include <memory>

#include <GeographicLib/Geodesic.hpp>

#include "core/mission/mission_json.hpp"
#include "core/planning/plan_output.hpp"
#include "core/planning/route_visibility.hpp"
#include "tests/ui/ui_test_support.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/main_window/main_window.hpp"
#include "ui/map/map_route_editor.hpp"
#include "ui/map/map_widget.hpp"
#include "ui/panels/mission_summary_panel.hpp"
#include "ui/panels/route_panel.hpp"
#include "ui/panels/route_table.hpp"
#include "ui/worker/compute_controller.hpp"

using namespace vizir;
using namespace vizir::ui;

namespace {

// The point across_m right of the ground track at t (the track's azimuth from t to t + 10 s),
// along_m further along it.
LatLonDeg besideTrack(const ComputeResult& r, double t_s, double across_m, double along_m = 0.0) {
  const GuidanceEnvironment& env = *r.environment;
  const Ellipsoid& e = env.ellipsoid();
  const Geodetic a = e.toGeodetic(env.at(t_s).ecef.r_m);
  const Geodetic b = e.toGeodetic(env.at(t_s + 10.0).ecef.r_m);
  const GeographicLib::Geodesic g(e.a_m(), e.f());
  const double d = 180.0 / M_PI;
  double s12 = 0, azi1 = 0, azi2 = 0, lat = 0, lon = 0, lat2 = 0, lon2 = 0;
  g.Inverse(a.lat_rad * d, a.lon_rad * d, b.lat_rad * d, b.lon_rad * d, s12, azi1, azi2);
  g.Direct(a.lat_rad * d, a.lon_rad * d, azi1, along_m, lat, lon);
  g.Direct(lat, lon, azi1 + 90.0, across_m, lat2, lon2);
  return {lat2, lon2};
}

}  // namespace

class PlannerDayTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  test::RecordingPrompts::Log log_;

  // Two clicks and Enter with the orthodromic tool, the screen places taken just before each
  // click (the map may move between clicks).
  static void drawRoute(MainWindow& w, const LatLonDeg& a, const LatLonDeg& b) {
    MapWidget* map = w.mapWidget();
    w.drawAction(static_cast<int>(RouteKind::Orthodromic))->trigger();
    for (const LatLonDeg& p : {a, b}) {
      QTest::mouseClick(map, Qt::LeftButton, {}, map->view().toScreen(p.lat_deg, p.lon_deg).toPoint());
      w.computeNow();
    }
    QTest::keyClick(map, Qt::Key_Return);
    w.drawAction(std::nullopt)->trigger();
  }

 private slots:
  void initTestCase() { test::isolateSettings(tmp_); }

  void drawThreeRoutesOutOfOrderAFourthFailsUndoExport() {
    if (test::demoMissionPath().isEmpty()) QSKIP("no demo mission");
    Mission empty = loadMission(test::demoMissionPath().toStdString());
    empty.routes.clear();
    const QString path = tmp_.filePath("day.json");
    test::writeMission(empty, path);

    MainWindowOptions o;
    o.persistLayout = false;
    o.autosave = false;
    o.recoveryDir = tmp_.filePath("recovery");
    MainWindow w(o);
    w.setPrompts(std::make_unique<test::RecordingPrompts>(&log_));
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.computation()->setAutoCompute(false);
    QVERIFY(w.openFile(path));
    w.computeNow();
    const ComputeResultPtr base = w.computation()->result();
    QVERIFY(base && base->environment && base->ground_track.size() > 10);

    // Drawn at the track's place at 1000 s, 300 s and 650 s: the file's order is not the time's.
    // Each route is 150 km long, 60 km right of the track (about 5 deg off nadir).
    const double drawn[3] = {1000.0, 300.0, 650.0};
    std::vector<QByteArray> before;  // the document before each undo step
    for (int k = 0; k < 3; ++k) {
      const int steps = w.document()->undoStack()->count();
      const QByteArray snap = QByteArray::fromStdString(missionToJson(w.document()->mission()));
      drawRoute(w, besideTrack(*base, drawn[k], 60e3), besideTrack(*base, drawn[k], 60e3, 150e3));
      QCOMPARE(w.document()->undoStack()->count(), steps + 2);  // add route, add point
      before.push_back(snap);
      const RouteSpec& r = w.document()->mission().routes.at(k);
      // Its start: in the pass where it was drawn, the whole route seen throughout.
      QVERIFY2(std::abs(r.start_s - drawn[k]) < 120.0, qPrintable(QString::number(r.start_s)));
      w.computeNow();
      const ComputeResultPtr res = w.computation()->result();
      QCOMPARE(res->routes.size(), size_t(k + 1));
      QVERIFY2(res->routes[k].error.empty(), res->routes[k].error.c_str());
      QVERIFY(res->routes[k].guidance && res->routes[k].simulation);
      const double limit = w.document()->mission().spacecraft.max_off_nadir_deg;
      for (double t = res->routes[k].t0_s; t <= res->routes[k].t1_s; t += 2.0)
        QVERIFY(routeSeenAt(*res->environment, r.points_deg, r.height_m, limit, t));
    }
    // Computed in time order: the plan's stretches follow the starts, the index the file's.
    {
      const ComputeResultPtr res = w.computation()->result();
      QVERIFY(res->full_plan);
      std::vector<int> order;
      for (const RouteGuidance& g : res->full_plan->routes())
        if (g.route_index >= 0) order.push_back(g.route_index);
      QCOMPARE(order, (std::vector<int>{1, 2, 0}));
    }

    // A fourth route where no pass sees it (2500 km off the track): marked, the others stay.
    const QByteArray snap4 = QByteArray::fromStdString(missionToJson(w.document()->mission()));
    drawRoute(w, besideTrack(*base, 650.0, 2500e3), besideTrack(*base, 650.0, 2500e3, 150e3));
    w.computeNow();
    const ComputeResultPtr res = w.computation()->result();
    QCOMPARE(res->routes.size(), size_t(4));
    QVERIFY(!res->routes[3].error.empty());
    QVERIFY2(QString::fromStdString(res->routes[3].error).startsWith(QStringLiteral("/routes/3 ('Route 4'): ")),
             res->routes[3].error.c_str());
    for (int k = 0; k < 3; ++k) QVERIFY2(res->routes[k].error.empty() && res->routes[k].simulation, res->routes[k].error.c_str());
    QVERIFY(res->ground_track.size() > 10);
    QVERIFY(res->computation && res->computation->simulation.size() == res->full_plan->routes().size());
    // Marked in the route table (tool tip) and in the route panel.
    QTreeWidgetItem* row = w.summaryPanel()->routeTable()->topLevelItem(3);
    QVERIFY(row && row->toolTip(0).contains(QString::fromStdString(res->routes[3].error)));
    QVERIFY(!w.summaryPanel()->routeTable()->topLevelItem(0)->toolTip(0).contains(QStringLiteral("No answer")));
    w.routePanel()->setRoute(3);
    QVERIFY(w.routePanel()->problemsLabel()->text().contains(QString::fromStdString(res->routes[3].error)));

    // The export equals the command line's files (--keep-going: route 3 has no answer).
    const QString mission_file = tmp_.filePath("day_saved.json");
    test::writeMission(w.document()->mission(), mission_file);
    const QString window_dir = tmp_.filePath("window"), cli_dir = tmp_.filePath("cli");
    QVERIFY(QDir().mkpath(window_dir) && QDir().mkpath(cli_dir));
    writeMissionFiles(*res->computation, window_dir.toStdString(), kDefaultGuidanceStep_s);
    QProcess g, s;
    g.start(QStringLiteral(VIZIR_CLI), {QStringLiteral("guidance"), mission_file, QStringLiteral("--keep-going"),
                                        QStringLiteral("--out"), cli_dir + QStringLiteral("/guidance.csv")});
    QVERIFY(g.waitForFinished(120000));
    QCOMPARE(g.exitCode(), 0);
    QVERIFY(g.readAllStandardError().contains("/routes/3"));
    s.start(QStringLiteral(VIZIR_CLI), {QStringLiteral("simulate"), mission_file, QStringLiteral("--keep-going"),
                                        QStringLiteral("--step"), QStringLiteral("0.5"), QStringLiteral("--out"),
                                        cli_dir + QStringLiteral("/sim.csv"), QStringLiteral("--summary"),
                                        cli_dir + QStringLiteral("/summary.json")});
    QVERIFY(s.waitForFinished(120000));
    QCOMPARE(s.exitCode(), 0);
    for (const char* f : {"guidance.csv", "sim.csv", "summary.json"}) {
      const QByteArray a = test::readAll(window_dir + QChar('/') + QLatin1String(f));
      QVERIFY(a.size() > 200);
      QVERIFY2(a == test::readAll(cli_dir + QChar('/') + QLatin1String(f)), f);
    }

    // Undo restores each step: the fourth route, then each drawn route (point, then route).
    QUndoStack* undo = w.document()->undoStack();
    auto now = [&w] { return QByteArray::fromStdString(missionToJson(w.document()->mission())); };
    undo->undo();
    undo->undo();
    QCOMPARE(now(), snap4);
    for (int k = 2; k >= 0; --k) {
      undo->undo();
      QCOMPARE(w.document()->mission().routes.size(), size_t(k + 1));
      undo->undo();
      QCOMPARE(now(), before[static_cast<size_t>(k)]);
    }
    QVERIFY(w.document()->mission().routes.empty());
  }
};

QTEST_MAIN(PlannerDayTest)
#include "planner_day_test.moc"
