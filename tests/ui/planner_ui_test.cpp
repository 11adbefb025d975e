// The window as a Qt user expects it while planning: the map holds still while a route
// is drawn (each click recomputes, the map's transform does not change), the status bar says
// what a click and the keys do, tools' tips say what they do, new routes are named (and renamed
// in the table), single-letter tool shortcuts act on the map only (not while typing elsewhere),
// Ctrl+Y redoes and Ctrl+Shift+S saves as, a field is flagged as it is typed, at 1280x800 every
// dock tab reads in full and the route table shows rows enough, Alt+3 shows and raises the 3D
// view. No timing: waits are for signals, with generous limits.
#include <QAction>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QStatusBar>
#include <QStyle>
#include <QTabBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "core/mission/mission_json.hpp"
#include "tests/ui/ui_test_support.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/document/replace_mission_command.hpp"
#include "ui/main_window/main_window.hpp"
#include "ui/map/map_model.hpp"
#include "ui/map/map_route_editor.hpp"
#include "ui/map/map_widget.hpp"
#include "ui/panels/mission_form_panel.hpp"
#include "ui/panels/mission_summary_panel.hpp"
#include "ui/panels/route_panel.hpp"
#include "ui/panels/route_table.hpp"
#include "ui/util/field_problems.hpp"
#include "ui/view3d/view3d_feature.hpp"
#include "ui/worker/compute_controller.hpp"

using namespace vizir;
using namespace vizir::ui;

namespace {

struct Transform {
  double lat, lon, dpp;
  bool operator==(const Transform& o) const { return lat == o.lat && lon == o.lon && dpp == o.dpp; }
};
Transform transformOf(const MapWidget* map) {
  return {map->view().centreLat_deg(), map->view().centreLon_deg(), map->view().degPerPx()};
}

QPoint at(const MapWidget* map, double lat, double lon) { return map->view().toScreen(lat, lon).toPoint(); }

QDockWidget* dock(const MainWindow& w, const char* name) {
  return w.findChild<QDockWidget*>(QString::fromLatin1(name));
}

/// The tab bar that holds the dock titled `title`, and the tab's index.
std::pair<QTabBar*, int> tabOf(const MainWindow& w, const QString& title) {
  for (QTabBar* bar : w.findChildren<QTabBar*>())
    for (int i = 0; i < bar->count(); ++i)
      if (bar->tabText(i) == title && bar->isVisible()) return {bar, i};
  return {nullptr, -1};
}

}  // namespace

class PlannerUiTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  test::RecordingPrompts::Log log_;

  std::unique_ptr<MainWindow> makeWindow(QSize size = {1280, 800}) {
    MainWindowOptions o;
    o.persistLayout = false;
    o.autosave = false;
    auto w = std::make_unique<MainWindow>(o);
    log_ = {};
    w->setPrompts(std::make_unique<test::RecordingPrompts>(&log_));
    w->resize(size);
    w->show();
    if (!QTest::qWaitForWindowActive(w.get())) return nullptr;
    return w;
  }

 private slots:
  void initTestCase() { test::isolateSettings(tmp_); }

  void mapHoldsStillWhileDrawing() {
    auto w = makeWindow();
    QVERIFY(w);
    QVERIFY(w->openFile(test::demoMissionPath()));
    MapWidget* map = w->mapWidget();
    QVERIFY(!map->touched());
    const Transform opened = transformOf(map);
    // Untouched, the map is centred on the routes (over Europe), not on Greenwich.
    QVERIFY2(std::abs(opened.lon) > 1.0, qPrintable(QString::number(opened.lon)));
    w->setMissionTime(700.0);
    w->drawAction(static_cast<int>(RouteKind::Curve))->trigger();
    // Points far east of the demo routes: a map that re-centred on the routes' mean longitude
    // would move by tens of pixels at each click.
    const double pts[4][2] = {{44.0, 60.0}, {45.0, 62.0}, {45.5, 64.5}, {46.5, 66.0}};
    w->computation()->setAutoCompute(false);  // recomputed here, on this thread, after each click
    QSignalSpy results(w->computation(), &ComputeController::resultChanged);
    for (const auto& p : pts) {
      QTest::mouseClick(map, Qt::LeftButton, {}, at(map, p[0], p[1]));
      QVERIFY(transformOf(map) == opened);
      w->computeNow();
      QVERIFY(transformOf(map) == opened);
    }
    QCOMPARE(results.count(), 4);
    QTest::keyClick(map, Qt::Key_Return);
    const int k = w->routeEditor()->drawingRoute() < 0 ? w->mapModel()->selectedRoute() : -1;
    QVERIFY(k >= 0);
    const RouteSpec& r = w->document()->mission().routes[k];
    QCOMPARE(r.points_deg.size(), std::size_t(4));
    for (int i = 0; i < 4; ++i) {  // each point where it was aimed, within a pixel
      QVERIFY(std::abs(r.points_deg[i].lat_deg - pts[i][0]) <= 1.01 * opened.dpp);
      QVERIFY(std::abs(r.points_deg[i].lon_deg - pts[i][1]) <= 1.01 * opened.dpp);
    }
    // Undo does not move it either; opening a mission fits the map to it again.
    w->document()->undoStack()->undo();
    QVERIFY(transformOf(map) == opened);
    QVERIFY(map->touched());
    QVERIFY(w->openFile(test::demoMissionPath()));
    QVERIFY(!map->touched());
    QVERIFY(transformOf(map) == opened);
  }

  void panAndZoomAreKept() {
    auto w = makeWindow();
    QVERIFY(w);
    QVERIFY(w->openFile(test::demoMissionPath()));
    w->computation()->setAutoCompute(false);
    MapWidget* map = w->mapWidget();
    QTest::mousePress(map, Qt::LeftButton, {}, QPoint(300, 200));
    QTest::mouseMove(map, QPoint(360, 230));
    QTest::mouseRelease(map, Qt::LeftButton, {}, QPoint(360, 230));
    const Transform panned = transformOf(map);
    // An edit elsewhere (a route added from the document) leaves the user's view alone.
    Mission m = w->document()->mission();
    RouteSpec far = m.routes[1];
    far.start_s = 2000.0;
    for (auto& p : far.points_deg) p.lon_deg += 90.0;
    m.routes.push_back(far);
    w->document()->undoStack()->push(new ReplaceMissionCommand(w->document(), m, QStringLiteral("far")));
    QVERIFY(transformOf(map) == panned);
  }

  void statusBarHintWhileDrawing() {
    auto w = makeWindow();
    QVERIFY(w);
    QVERIFY(w->openFile(test::demoMissionPath()));
    w->computation()->setAutoCompute(false);
    auto* hint = w->findChild<QLabel*>(QStringLiteral("drawHint"));
    auto* file = w->findChild<QLabel*>(QStringLiteral("fileLabel"));
    QVERIFY(hint && file);
    QVERIFY(!hint->isVisible());
    QVERIFY(file->isVisible());
    MapWidget* map = w->mapWidget();
    w->drawAction(static_cast<int>(RouteKind::Orthodromic))->trigger();
    QVERIFY(hint->isVisible());
    QVERIFY(!file->isVisible());
    QVERIFY2(hint->text().contains(QStringLiteral("click")), qPrintable(hint->text()));
    QVERIFY(map->hasFocus());  // picking a tool gives the map the keys
    const std::size_t n0 = w->document()->mission().routes.size();
    QTest::mouseClick(map, Qt::LeftButton, {}, at(map, 44.0, 9.0));
    QTest::mouseClick(map, Qt::LeftButton, {}, at(map, 46.0, 10.0));
    for (const char* word : {"Enter", "double-click", "Backspace", "Esc", "2 of at least 2"})
      QVERIFY2(hint->text().contains(QLatin1String(word)), qPrintable(hint->text()));
    const int k = w->routeEditor()->drawingRoute();
    QVERIFY(k >= 0);
    // Backspace takes the last point back; Esc cancels the route; Esc again leaves the tool.
    QTest::keyClick(map, Qt::Key_Backspace);
    QCOMPARE(w->document()->mission().routes[k].points_deg.size(), std::size_t(1));
    QVERIFY2(hint->text().contains(QStringLiteral("1 of at least 2")), qPrintable(hint->text()));
    QCOMPARE(w->routeEditor()->drawingRoute(), k);
    QTest::keyClick(map, Qt::Key_Escape);
    QCOMPARE(w->document()->mission().routes.size(), n0);
    QCOMPARE(w->routeEditor()->drawingRoute(), -1);
    QVERIFY(w->routeEditor()->drawKind().has_value());
    QVERIFY(hint->isVisible());
    w->document()->undoStack()->undo();  // the cancel is one undoable step
    QCOMPARE(w->document()->mission().routes.size(), n0 + 1);
    QTest::keyClick(map, Qt::Key_Escape);
    QVERIFY(!w->routeEditor()->drawKind().has_value());
    QVERIFY(!hint->isVisible());
    QVERIFY(file->isVisible());
  }

  void toolTipsSayWhatToolsDo() {
    auto w = makeWindow();
    QVERIFY(w);
    for (std::optional<int> kind : {std::optional<int>(), std::optional<int>(0), std::optional<int>(1),
                                    std::optional<int>(2), std::optional<int>(3), std::optional<int>(4)}) {
      QAction* a = w->drawAction(kind);
      QVERIFY(a);
      const QString tip = a->toolTip();
      QVERIFY2(tip.size() > a->text().size() + 30, qPrintable(tip));  // more than the name
      QVERIFY2(tip.contains(a->shortcut().toString(QKeySequence::NativeText)), qPrintable(tip));
      QVERIFY(!a->statusTip().isEmpty());
    }
  }

  void newRoutesAreNamedAndRenamedInTheTable() {
    auto w = makeWindow();
    QVERIFY(w);
    QVERIFY(w->openFile(test::demoMissionPath()));
    w->computation()->setAutoCompute(false);
    MapWidget* map = w->mapWidget();
    w->drawAction(static_cast<int>(RouteKind::Stereo))->trigger();
    QTest::mouseClick(map, Qt::LeftButton, {}, at(map, 45.0, 10.0));
    QTest::mouseClick(map, Qt::LeftButton, {}, at(map, 47.0, 12.0));  // a stereo route per click
    const Mission& m = w->document()->mission();
    QCOMPARE(m.routes.size(), std::size_t(5));
    QStringList names;
    for (const RouteSpec& r : m.routes) names << QString::fromStdString(r.name);
    QVERIFY2(names.contains(QStringLiteral("Route 4")) && names.contains(QStringLiteral("Route 5")),
             qPrintable(names.join(", ")));
    RouteTable* table = w->summaryPanel()->routeTable();
    const int k = static_cast<int>(names.indexOf(QStringLiteral("Route 4")));
    QTreeWidgetItem* row = table->topLevelItem(k);
    QCOMPARE(row->text(RouteTable::kName), QStringLiteral("Route 4"));
    QVERIFY(row->flags() & Qt::ItemIsEditable);
    // Typed in the table: one undoable rename.
    table->editItem(row, RouteTable::kName);
    auto* editor = qobject_cast<QLineEdit*>(QApplication::focusWidget());
    QVERIFY(editor);
    editor->selectAll();
    QTest::keyClicks(editor, QStringLiteral("Alps"));
    QTest::keyClick(editor, Qt::Key_Return);
    QTRY_COMPARE_WITH_TIMEOUT(w->document()->mission().routes[k].name, std::string("Alps"), 10000);  // committed queued
    QCOMPARE(table->topLevelItem(k)->text(RouteTable::kName), QStringLiteral("Alps"));
    w->document()->undoStack()->undo();
    QCOMPARE(w->document()->mission().routes[k].name, std::string("Route 4"));
    QCOMPARE(MapRouteEditor::newRouteName(w->document()->mission()), std::string("Route 6"));
  }

  void toolShortcutsActOnTheMapOnly() {
    auto w = makeWindow();
    QVERIFY(w);
    QVERIFY(w->openFile(test::demoMissionPath()));
    w->computation()->setAutoCompute(false);
    w->mapModel()->select(0);
    auto* name = w->routePanel()->findChild<QLineEdit*>();
    QVERIFY(name && name->isEnabled());
    name->setFocus();
    QVERIFY(QTest::qWaitFor([&] { return name->hasFocus(); }, 5000));
    QTest::keyClicks(name, QStringLiteral(" toscana"));  // t, o, s, c, a: five tools' keys
    QVERIFY(!w->routeEditor()->drawKind().has_value());
    QVERIFY(name->text().endsWith(QStringLiteral(" toscana")));
    // Nor in a table that takes keys to start editing a cell.
    QTableWidget* arrays = w->missionForms()->arraysTable();
    arrays->setFocus();
    arrays->setCurrentCell(0, 0);
    QTest::keyClick(arrays, Qt::Key_A);
    QVERIFY(!w->routeEditor()->drawKind().has_value());
    // On the map they pick the tools.
    w->mapWidget()->setFocus();
    QVERIFY(QTest::qWaitFor([&] { return w->mapWidget()->hasFocus(); }, 5000));
    QTest::keyClick(w->mapWidget(), Qt::Key_O);
    QCOMPARE(w->routeEditor()->drawKind(), std::optional<RouteKind>(RouteKind::Orthodromic));
    QTest::keyClick(w->mapWidget(), Qt::Key_S);
    QVERIFY(!w->routeEditor()->drawKind().has_value());
  }

  void redoAndSaveAsKeys() {
    auto w = makeWindow();
    QVERIFY(w);
    QVERIFY(w->openFile(test::demoMissionPath()));
    w->computation()->setAutoCompute(false);
    QUndoStack* undo = w->document()->undoStack();
    Mission m = w->document()->mission();
    m.orbit.inclination_deg += 1.0;
    undo->push(new ReplaceMissionCommand(w->document(), m, QStringLiteral("inclination")));
    undo->undo();
    QCOMPARE(undo->index(), 0);
    QTest::keyClick(w.get(), Qt::Key_Y, Qt::ControlModifier);
    QCOMPARE(undo->index(), 1);
    undo->undo();
    QTest::keyClick(w.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(undo->index(), 1);
    QTest::keyClick(w.get(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(undo->index(), 0);
    // Save As would open a file dialog: the key's action is what is checked.
    QAction* saveAs = w->saveAsAction();
    QObject::disconnect(saveAs, &QAction::triggered, w.get(), nullptr);
    QSignalSpy spy(saveAs, &QAction::triggered);
    QTest::keyClick(w.get(), Qt::Key_S, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(spy.count(), 1);
  }

  void fieldFlaggedWhileTyped() {
    auto w = makeWindow();
    QVERIFY(w);
    QVERIFY(w->openFile(test::demoMissionPath()));
    w->computation()->setAutoCompute(false);
    QDoubleSpinBox* alt = w->missionForms()->field(QStringLiteral("/orbit/altitude_km"));
    QVERIFY(alt);
    QVERIFY(!isMarked(alt));
    const double before = w->document()->mission().orbit.altitude_km;
    alt->setFocus();
    alt->selectAll();
    QTest::keyClicks(alt, QStringLiteral("90"));  // below the 150 km the validator allows
    QVERIFY(isMarked(alt));
    QVERIFY2(alt->toolTip().contains(QStringLiteral("/orbit/altitude_km")), qPrintable(alt->toolTip()));
    QCOMPARE(w->document()->mission().orbit.altitude_km, before);  // nothing committed yet
    QTest::keyClicks(alt, QStringLiteral("0"));  // 900 km: right again
    QVERIFY(!isMarked(alt));
    QTest::keyClick(alt, Qt::Key_Backspace);
    QTest::keyClick(alt, Qt::Key_Backspace);  // 9 km
    QVERIFY(isMarked(alt));
    QTest::keyClick(alt, Qt::Key_Return);  // committed: still flagged, as the mission is wrong
    QCOMPARE(w->document()->mission().orbit.altitude_km, 9.0);
    QVERIFY(isMarked(alt));
    w->document()->undoStack()->undo();
    QVERIFY(!isMarked(alt));

    // A route's start, in the route panel, at the field: overlapping the next route.
    w->mapModel()->select(0);
    QDoubleSpinBox* start = w->routePanel()->startBox();
    start->setFocus();
    start->selectAll();
    QTest::keyClicks(start, QStringLiteral("710"));
    QVERIFY(isMarked(start));
    QVERIFY2(start->toolTip().contains(QStringLiteral("start_s")), qPrintable(start->toolTip()));
    QCOMPARE(w->document()->mission().routes[0].start_s, 535.0);
  }

  void dockTabsReadInFullAt1280x800() {
    auto w = makeWindow({1280, 800});
    QVERIFY(w);
    QVERIFY(w->openFile(test::demoMissionPath()));
    dock(*w, "telemetryDock")->show();  // as after File > Open Telemetry
    QApplication::processEvents();
    int tabs = 0;
    for (QTabBar* bar : w->findChildren<QTabBar*>()) {
      if (!bar->isVisible()) continue;
      const int pad = bar->style()->pixelMetric(QStyle::PM_TabBarTabHSpace, nullptr, bar);
      for (int i = 0; i < bar->count(); ++i, ++tabs) {
        const QRect r = bar->tabRect(i);
        const int text = bar->fontMetrics().horizontalAdvance(bar->tabText(i));
        QVERIFY2(r.width() >= text + pad && bar->rect().contains(r),
                 qPrintable(QStringLiteral("tab \"%1\": %2 px for %3 px of text and %4 of margins, bar %5 px")
                                .arg(bar->tabText(i)).arg(r.width()).arg(text).arg(pad).arg(bar->width())));
      }
    }
    QVERIFY(tabs >= 7);  // every dock but the messages' and the telemetry's is in a tab group
    // The route table shows rows enough to plan a day: at least 8 without scrolling.
    RouteTable* table = w->summaryPanel()->routeTable();
    const int rowH = table->sizeHintForRow(0);
    QVERIFY(rowH > 0);
    QVERIFY2(table->viewport()->height() >= 8 * rowH,
             qPrintable(QStringLiteral("%1 px for rows of %2 px").arg(table->viewport()->height()).arg(rowH)));
  }

  void alt3ShowsAndRaisesThe3DView() {
    auto w = makeWindow();
    QVERIFY(w);
    QDockWidget* view3d = w->view3d()->dock();
    // A tab behind another: open (not hidden) but out of view.
    auto inView = [&] { return !view3d->isHidden() && !view3d->visibleRegion().isEmpty(); };
    auto [bar, index] = tabOf(*w, view3d->windowTitle());
    QVERIFY(bar);
    bar->setCurrentIndex(index == 0 ? 1 : 0);
    QApplication::processEvents();
    QVERIFY(!view3d->isHidden());
    QVERIFY(!inView());
    QTest::keyClick(w.get(), Qt::Key_3, Qt::AltModifier);  // QDockWidget's own toggle hid it here
    QVERIFY(inView());
    QCOMPARE(bar->currentIndex(), index);
    // Closed, Alt+3 brings it back in front; in view, Alt+3 closes it.
    view3d->close();
    QVERIFY(view3d->isHidden());
    QTest::keyClick(w.get(), Qt::Key_3, Qt::AltModifier);
    QVERIFY(inView());
    QTest::keyClick(w.get(), Qt::Key_3, Qt::AltModifier);
    QVERIFY(view3d->isHidden());
  }
};

QTEST_MAIN(PlannerUiTest)
#include "planner_ui_test.moc"
