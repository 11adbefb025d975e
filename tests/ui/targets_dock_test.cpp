// The Targets dock on the demo mission and the README's demo targets: the dock lists the
// targets of a mission (name, kind, priority) and loading them is one undo step; a bad GeoJSON
// puts the reader's FILE: /json/pointer message in the Messages dock and changes nothing; a
// priority edit is one undo step; the worker's windows equal core's computeOpportunities for the
// same inputs (what `vizir-cli opportunities` calls: the same windows.csv text) and the table
// shows them; Plan adds the plan's routes (planTargets' own) and ONE undo removes them all, the
// targets not planned listed with their reasons in the Messages dock; cancel stops the worker
// (cancelled, no result, nothing added); the map's Targets layer draws each target in its
// verdict's colour where it lies and goes with its View > Map Layers entry. No timing assertions.
#include <QAction>
#include <QDoubleSpinBox>
#include <QToolButton>
#include <QMenu>
#include <QPainter>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>
#include <sstream>

#include "core/mission/mission_json.hpp"
#include "core/mission/targets_geojson.hpp"
#include "core/opportunity/opportunities.hpp"
#include "core/opportunity/target_plan.hpp"
#include "tests/ui/ui_test_support.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/main_window/main_window.hpp"
#include "ui/map/map_layers_menu.hpp"
#include "ui/map/map_model.hpp"
#include "ui/map/map_painter.hpp"
#include "ui/map/map_view.hpp"
#include "ui/map/map_widget.hpp"
#include "ui/targets/target_verdicts.hpp"
#include "ui/targets/targets_dock.hpp"
#include "ui/targets/targets_feature.hpp"
#include "ui/targets/targets_session.hpp"
#include "ui/timeline/time_source.hpp"
#include "ui/worker/compute_controller.hpp"

using namespace vizir;
using namespace vizir::ui;

namespace {

constexpr double kT0_s = 0.0, kT1_s = 21600.0;  // the README's worked example

QString demoTargetsPath() {
  return QStringLiteral(VIZIR_SOURCE_DIR "/resources/targets/demo_targets.geojson");
}

std::string csvOf(const Mission& m, const std::vector<Opportunity>& ops) {
  std::ostringstream s;
  writeOpportunitiesCsv(s, m, m.targets, ops);
  return s.str();
}

int rowOf(QTableWidget* t, const QString& name) {
  for (int r = 0; r < t->rowCount(); ++r)
    if (t->item(r, 0)->text() == name) return r;
  return -1;
}

}  // namespace

class TargetsDockTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  test::RecordingPrompts::Log log_;
  std::unique_ptr<MainWindow> w_;

  TargetsFeature* feature() const { return w_->targets(); }
  TargetsDockWidget* dock() const { return feature()->dockWidget(); }
  TargetsSession* session() const { return feature()->session(); }
  MissionDocument* doc() const { return w_->document(); }

  void setSpan(double t0, double t1) {
    dock()->fromBox()->setValue(t0);
    dock()->toBox()->setValue(t1);
  }

 private slots:
  void initTestCase() {
    test::isolateSettings(tmp_);
    if (test::demoMissionPath().isEmpty()) QSKIP("no demo mission");
    MainWindowOptions o;
    o.persistLayout = false;
    o.autosave = false;
    w_ = std::make_unique<MainWindow>(o);
    w_->setPrompts(std::make_unique<test::RecordingPrompts>(&log_));
    w_->computation()->setAutoCompute(false);
    QVERIFY(w_->openFile(test::demoMissionPath()));
    QVERIFY(doc()->mission().targets.empty());
  }

  void dockListsTheMissionsTargets() {
    QVERIFY(!dock()->planButton()->isEnabled());  // nothing to plan yet
    QVERIFY(feature()->loadFile(demoTargetsPath()));
    const std::vector<TargetSpec> expected = loadTargetsGeoJson(demoTargetsPath().toStdString());
    QCOMPARE(doc()->mission().targets.size(), expected.size());
    QTableWidget* t = dock()->targetsTable();
    QCOMPARE(t->rowCount(), int(expected.size()));
    for (int k = 0; k < t->rowCount(); ++k) {
      QCOMPARE(t->item(k, TargetsDockWidget::kName)->text(), QString::fromStdString(expected[k].name));
      QCOMPARE(t->item(k, TargetsDockWidget::kPriority)->data(Qt::EditRole).toInt(), expected[k].priority);
      QCOMPARE(t->item(k, TargetsDockWidget::kKind)->text().startsWith(QStringLiteral("area")),
               expected[k].kind == TargetKind::Area);
    }
    QVERIFY(dock()->planButton()->isEnabled());
    // One undo step: undone, no targets; redone, all of them.
    doc()->undoStack()->undo();
    QCOMPARE(t->rowCount(), 0);
    doc()->undoStack()->redo();
    QCOMPARE(t->rowCount(), int(expected.size()));
    // The targets are kept in the mission file.
    const QString saved = tmp_.filePath(QStringLiteral("with_targets.json"));
    QVERIFY(w_->saveTo(saved));
    QCOMPARE(loadMission(saved.toStdString()).targets.size(), expected.size());
  }

  void badGeoJsonNamesFileAndPointer() {
    const QString bad = tmp_.filePath(QStringLiteral("bad.geojson"));
    test::writeText(bad, R"({"type": "FeatureCollection", "features": [
      {"type": "Feature", "properties": {"name": "line"},
       "geometry": {"type": "LineString", "coordinates": [[0, 0], [1, 1]]}}]})");
    const size_t before = doc()->mission().targets.size();
    const int steps = doc()->undoStack()->count();
    QVERIFY(!feature()->loadFile(bad));
    QCOMPARE(doc()->mission().targets.size(), before);
    QCOMPARE(doc()->undoStack()->count(), steps);
    const QString messages = w_->messages()->toPlainText();
    QVERIFY2(messages.contains(QStringLiteral("bad.geojson: /features/0/geometry/type")), qPrintable(messages));
    QVERIFY(!log_.errorSummaries.isEmpty());
  }

  void priorityEditIsOneUndoStep() {
    QTableWidget* t = dock()->targetsTable();
    const int row = rowOf(t, QStringLiteral("Paris"));
    QVERIFY(row >= 0);
    const int was = doc()->mission().targets[row].priority;
    t->item(row, TargetsDockWidget::kPriority)->setData(Qt::EditRole, 7);
    QTRY_COMPARE(doc()->mission().targets[row].priority, 7);  // the edit goes in queued
    QCOMPARE(t->item(row, TargetsDockWidget::kPriority)->data(Qt::EditRole).toInt(), 7);
    doc()->undoStack()->undo();
    QCOMPARE(doc()->mission().targets[row].priority, was);
    QCOMPARE(t->item(row, TargetsDockWidget::kPriority)->data(Qt::EditRole).toInt(), was);
  }

  void workerWindowsEqualCore() {
    setSpan(kT0_s, kT1_s);
    QSignalSpy computed(session(), &TargetsSession::computed);
    QSignalSpy progressed(session(), &TargetsSession::progressed);
    dock()->opportunitiesButton()->click();
    QVERIFY(session()->isBusy());
    session()->waitForIdle();
    QCOMPARE(computed.count(), 1);
    QVERIFY(progressed.count() > 0);
    const TargetsRunPtr run = session()->result();
    QVERIFY(run && !run->plan);
    // The same inputs through core's function (what vizir-cli opportunities calls).
    const Mission& m = doc()->mission();
    const std::vector<Opportunity> core = computeOpportunities(m, m.targets, kT0_s, kT1_s);
    QCOMPARE(run->opportunities.size(), core.size());
    QVERIFY(core.size() >= 5);
    QCOMPARE(csvOf(run->mission, run->opportunities), csvOf(m, core));
    // The table shows each of them.
    QTableWidget* t = dock()->windowsTable();
    QCOMPARE(t->rowCount(), int(core.size()));
    for (int i = 0; i < t->rowCount(); ++i) {
      const Opportunity& o = core[i];
      QCOMPARE(t->item(i, TargetsDockWidget::kTarget)->text(), QString::fromStdString(m.targets[o.target].name));
      QCOMPARE(t->item(i, TargetsDockWidget::kOffNadir)->text(), QString::number(o.window.min_off_nadir_deg, 'f', 2));
      QCOMPARE(t->item(i, TargetsDockWidget::kSmear)->text(),
               o.quality.smear_px ? QString::number(*o.quality.smear_px, 'f', 3) : QString());
      QVERIFY(t->item(i, TargetsDockWidget::kVerdict)->text().startsWith(QString::fromLatin1(toString(o.quality.verdict))));
    }
    // Selecting a window moves the time to its least off-nadir angle.
    t->setCurrentCell(3, 0);
    QCOMPARE(w_->timeSource()->time_s(), core[3].window.t_min_off_nadir_s);
    // So does a click on a target's window in its timeline (the Windows column of the list).
    QTableWidget* list = dock()->targetsTable();
    list->resize(900, 400);
    list->setColumnWidth(TargetsDockWidget::kWindows, 400);
    const Opportunity& last = core.back();
    const QRect cellRect = list->visualRect(list->model()->index(last.target, TargetsDockWidget::kWindows));
    QVERIFY(cellRect.width() > 100);
    const double f = (0.5 * (last.window.t0_s + last.window.t1_s) - kT0_s) / (kT1_s - kT0_s);
    const QPoint click(cellRect.left() + 3 + int(f * (cellRect.width() - 6)), cellRect.center().y());
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, click);
    QCOMPARE(w_->timeSource()->time_s(), last.window.t_min_off_nadir_s);
    QCOMPARE(t->currentRow(), int(core.size()) - 1);
    // The targets' statuses reach the map: a target with an ok window is ok.
    const std::vector<TargetStatus>& st = w_->mapModel()->targetStatuses();
    QCOMPARE(st.size(), m.targets.size());
    for (const Opportunity& o : core)
      if (o.quality.verdict == OpportunityVerdict::Ok) QCOMPARE(st[o.target].verdict, TargetVerdict::Ok);
  }

  void cancelStopsTheWorker() {
    const int steps = doc()->undoStack()->count();
    const TargetsRunPtr before = session()->result();
    setSpan(0.0, 7 * 86400.0);
    QSignalSpy cancelled(session(), &TargetsSession::cancelled);
    QSignalSpy computed(session(), &TargetsSession::computed);
    dock()->planButton()->click();
    QVERIFY(session()->isBusy());
    dock()->cancelButton()->click();
    session()->waitForIdle();
    QCOMPARE(cancelled.count(), 1);
    QCOMPARE(computed.count(), 0);
    QVERIFY(session()->result() == before);  // the previous result stays
    QCOMPARE(doc()->undoStack()->count(), steps);
    QVERIFY(dock()->planButton()->isEnabled());
    QVERIFY(w_->messages()->toPlainText().contains(QStringLiteral("Targets: cancelled")));
  }

  void planAddsRoutesAndOneUndoRemovesThem() {
    setSpan(kT0_s, kT1_s);
    const Mission start = doc()->mission();
    const size_t n_base = start.routes.size();
    dock()->planButton()->click();
    session()->waitForIdle();
    const TargetsRunPtr run = session()->result();
    QVERIFY(run && run->plan);
    // The core's plan of the same inputs (what vizir-cli plan writes).
    const TargetPlan core = planTargets(start, start.targets, kT0_s, kT1_s);
    QCOMPARE(missionToJson(run->plan->mission), missionToJson(core.mission));
    const size_t n = core.route_targets.size();
    QVERIFY(n >= 3);
    QCOMPARE(doc()->mission().routes.size(), n_base + n);
    QCOMPARE(missionToJson(doc()->mission()), missionToJson(core.mission));
    // Every target not planned is in the Messages dock with its reason, and in the list.
    const QString messages = w_->messages()->toPlainText();
    QVERIFY(!core.unplanned.empty());
    for (const UnplannedTarget& u : core.unplanned) {
      const QString line = QStringLiteral("Target '%1' not planned: %2")
                               .arg(QString::fromStdString(start.targets[u.target].name),
                                    QString::fromStdString(u.reason));
      QVERIFY2(messages.contains(line), qPrintable(line));
      QCOMPARE(w_->mapModel()->targetStatuses()[u.target].verdict, TargetVerdict::NotPlanned);
      const QTableWidgetItem* status = dock()->targetsTable()->item(u.target, TargetsDockWidget::kStatus);
      QCOMPARE(status->text(), QStringLiteral("not planned"));
      QVERIFY(status->toolTip().endsWith(QString::fromStdString(u.reason)));
    }
    for (int k : core.route_targets)
      QCOMPARE(w_->mapModel()->targetStatuses()[k].verdict, TargetVerdict::Ok);
    // One undo removes every planned route.
    doc()->undoStack()->undo();
    QCOMPARE(doc()->mission().routes.size(), n_base);
    QCOMPARE(missionToJson(doc()->mission()), missionToJson(start));
    doc()->undoStack()->redo();
    QCOMPARE(doc()->mission().routes.size(), n_base + n);
  }

  void targetsLayerDrawsVerdictColours() {
    MapModel model;
    Mission m;
    TargetSpec ok, bad, area;
    ok.name = "ok site";
    ok.point_deg = {20.0, 30.0};
    bad.name = "smeared";
    bad.point_deg = {-30.0, -60.0};
    area.name = "field";
    area.kind = TargetKind::Area;
    area.polygon_deg = {{40.0, 100.0}, {40.0, 120.0}, {55.0, 120.0}, {55.0, 100.0}};
    m.targets = {ok, bad, area};
    model.setMission(m);
    std::vector<TargetStatus> st(3);
    st[0].verdict = TargetVerdict::Ok;
    st[1].verdict = TargetVerdict::Smear;
    st[2].verdict = TargetVerdict::NotPlanned;
    model.setTargetStatuses(st);
    MapView view;
    view.setSize(QSizeF(720, 360));
    view.fitWorld(0.0);
    auto render = [&](bool layer) {
      QImage img(720, 360, QImage::Format_RGB32);
      QPainter p(&img);
      MapPaintOptions o;
      o.targets = layer;
      paintMap(p, view, model, o);
      return img;
    };
    auto near = [](QRgb a, const QColor& b) {
      return std::abs(qRed(a) - b.red()) <= 3 && std::abs(qGreen(a) - b.green()) <= 3 && std::abs(qBlue(a) - b.blue()) <= 3;
    };
    const QImage on = render(true), off = render(false);
    for (int k = 0; k < 2; ++k) {
      const QPoint at = view.toScreen(m.targets[k].point_deg.lat_deg, m.targets[k].point_deg.lon_deg).toPoint();
      const QColor c = verdictColour(st[k].verdict);
      QVERIFY2(near(on.pixel(at), c), qPrintable(QStringLiteral("target %1").arg(k)));
      QVERIFY(near(on.pixel(at + QPoint(3, 0)), c));  // a disc, not a dot
      QVERIFY(!near(off.pixel(at), c));
    }
    // The area's outline in its colour (grey), its inside tinted toward it.
    const QPoint edge = view.toScreen(47.5, 100.0).toPoint();
    bool outlined = false;
    for (int dx = -2; dx <= 2; ++dx) outlined |= near(on.pixel(edge + QPoint(dx, 0)), verdictColour(TargetVerdict::NotPlanned));
    QVERIFY(outlined);
    QVERIFY(on.pixel(view.toScreen(47.5, 110.0).toPoint()) != off.pixel(view.toScreen(47.5, 110.0).toPoint()));
    // View > Map Layers > Targets switches the window's layer.
    auto* layers = w_->findChild<QMenu*>(QStringLiteral("mapLayersMenu"));
    QVERIFY(layers);
    QAction* a = mapLayerAction(layers, QStringLiteral("mapLayerTargets"));
    QVERIFY(a && a->isChecked());
    a->trigger();
    QVERIFY(!w_->mapWidget()->paintOptions().targets);
    a->trigger();
    QVERIFY(w_->mapWidget()->paintOptions().targets);
  }

  void cleanupTestCase() { w_.reset(); }
};

QTEST_MAIN(TargetsDockTest)
#include "targets_dock_test.moc"
