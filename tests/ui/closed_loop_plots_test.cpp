// The closed loop in the views: the worker simulates every computed route after its guidance
// (same snapshot, progress and cancel); the plots gain torques, pointing, IMV, attitude and rate
// errors with the analytic bounds of `vizir-cli simulate --summary` as dashed horizontal lines,
// chosen with real mouse clicks on the tab bar; the CSV export carries them.
#include <QChart>
#include <QChartView>
#include <QLineSeries>
#include <QSignalSpy>
#include <QTabBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "core/mission/mission_json.hpp"
#include "core/simulation/sim_summary.hpp"
#include "tests/ui/ui_test_support.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/document/replace_mission_command.hpp"
#include "ui/plots/plots_panel.hpp"
#include "ui/plots/sim_plot_data.hpp"
#include "ui/worker/compute_controller.hpp"
#include "ui/worker/mission_computation.hpp"

using namespace vizir;
using namespace vizir::ui;

namespace {

const PlotGroup* groupNamed(const PlotData& d, const QString& title) {
  for (const PlotGroup& g : d.groups)
    if (g.title == title) return &g;
  return nullptr;
}

double maxOf(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v)
    if (std::isfinite(x)) m = std::max(m, std::abs(x));
  return m;
}

}  // namespace

class ClosedLoopPlotsTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  ComputeResultPtr demo_;

 private slots:
  void initTestCase() {
    test::isolateSettings(tmp_);
    demo_ = test::computeDemo();
    QVERIFY(demo_->errors.empty());
  }

  void everyRouteIsSimulated() {
    for (const RouteOutcome& o : demo_->routes) {
      QVERIFY(o.sim_error.empty());
      QVERIFY(o.simulation);
      const auto& rows = o.simulation->rows;
      QCOMPARE(rows.front().actual.t_s, o.t0_s);
      QVERIFY(std::abs(rows[1].actual.t_s - rows[0].actual.t_s - kSimOutputStep_s) < 1e-9);
      // The row at a route's end belongs to the slew that starts there (one loop through the
      // plan): the route's last row is within one output step of its end.
      QVERIFY(std::abs(rows.back().actual.t_s - o.t1_s) <= kSimOutputStep_s + 1e-9);
    }
  }

  void plotsCarryTheClosedLoopAndItsBounds() {
    const PlotData d = samplePlotData(*demo_, 1);  // the orthodromic route
    QStringList titles;
    for (const PlotGroup& g : d.groups) titles << g.title;
    // No wheels in the demo (ideal torquer): no wheel momentum group.
    QCOMPARE(titles, QStringList({"Attitude", "Rates", "Accelerations", "IMV residuals", "Torques",
                                  "Pointing error", "IMV errors", "Attitude error", "Rate error"}));
    const RouteSimulation& sim = *demo_->routes[1].simulation;
    const nlohmann::json summary = routeSummaryJson(sim);
    const PlotGroup* att = groupNamed(d, QStringLiteral("Attitude error"));
    QCOMPARE(att->series[1].name, QStringLiteral("bound_attitude_error_arcsec"));
    QVERIFY(att->series[1].bound);
    QCOMPARE(att->series[1].values.front(), summary["bound_attitude_error_arcsec"].get<double>());
    QCOMPARE(att->series[1].values.size(), d.t_s.size());
    // The plotted error is the simulation's row at the plot time (rows every 0.5 s too).
    const size_t i = 40;
    const SimRow& row = sim.rows[nearestSimRow(sim, d.t_s[i])];
    QCOMPARE(row.actual.t_s, d.t_s[i]);
    QCOMPARE(att->series[0].values[i], row.loop.attitude_error_rad * 180.0 / M_PI * 3600.0);
    const PlotGroup* rate = groupNamed(d, QStringLiteral("Rate error"));
    QCOMPARE(rate->series[1].values.front(), summary["bound_rate_error_deg_s"].get<double>());
    const PlotGroup* pointing = groupNamed(d, QStringLiteral("Pointing error"));
    QCOMPARE(pointing->series[1].values.front(), summary["estimate_pointing_error_m"].get<double>());
    const PlotGroup* imv = groupNamed(d, QStringLiteral("IMV errors"));
    QVERIFY(imv->series[6].mirrored);
    QCOMPARE(imv->series[6].values.front(), summary["estimate_imv_long_error_mm_s"].get<double>());
    QCOMPARE(imv->series[7].values.front(), summary["estimate_imv_trans_error_mm_s"].get<double>());
    const PlotGroup* torques = groupNamed(d, QStringLiteral("Torques"));
    QCOMPARE(torques->series[3].values.front(), sim.analysis.torque_limit_N_m);
    qInfo("orthodromic route: attitude error max %.4g arcsec (bound %.4g), rate error max %.4g deg/s "
          "(bound %.4g), pointing max %.4g m (estimate %.4g), |torque| max %.4g N m (limit %.4g)",
          maxOf(att->series[0].values), att->series[1].values.front(), maxOf(rate->series[0].values),
          rate->series[1].values.front(), maxOf(pointing->series[0].values), pointing->series[1].values.front(),
          std::max({maxOf(torques->series[0].values), maxOf(torques->series[1].values),
                    maxOf(torques->series[2].values)}),
          torques->series[3].values.front());
    // The actuators stay inside their limit on every route.
    for (int a = 0; a < 3; ++a)
      QVERIFY(maxOf(torques->series[a].values) <= torques->series[3].values.front() * (1 + 1e-12));
    // 000 §3.3's bounds assume an aligned start: the first route starts so (the demo has no
    // initial errors); later routes start with the errors the loop carried through the slew.
    const PlotData d0 = samplePlotData(*demo_, 0);
    const PlotGroup* att0 = groupNamed(d0, QStringLiteral("Attitude error"));
    const PlotGroup* rate0 = groupNamed(d0, QStringLiteral("Rate error"));
    QVERIFY(maxOf(att0->series[0].values) > 0.0);
    QVERIFY(maxOf(att0->series[0].values) <= att0->series[1].values.front());
    QVERIFY(maxOf(rate0->series[0].values) <= rate0->series[1].values.front());
  }

  void tabsChosenByMouseShowTheBoundLines() {
    PlotsPanel panel;
    panel.resize(900, 420);
    panel.setResult(demo_);
    panel.setTime(720.0);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QCOMPARE(panel.tabs()->count(), 9);
    QTabBar* bar = panel.tabs()->tabBar();
    const int tab = 7;  // "Attitude error"
    QCOMPARE(panel.tabs()->tabText(tab), QStringLiteral("Attitude error"));
    bar->setUsesScrollButtons(false);
    panel.resize(1400, 420);
    QApplication::processEvents();
    QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(tab).center());
    QCOMPARE(panel.tabs()->currentIndex(), tab);
    auto* view = qobject_cast<QChartView*>(panel.tabs()->currentWidget());
    QVERIFY(view);
    const double bound = groupNamed(panel.data(), QStringLiteral("Attitude error"))->series[1].values.front();
    int boundLines = 0;
    for (QAbstractSeries* s : view->chart()->series())
      if (s->property("bound").isValid()) {
        ++boundLines;
        QCOMPARE(s->property("bound").toDouble(), bound);
        QCOMPARE(s->name(), QStringLiteral("bound_attitude_error_arcsec"));
      }
    QCOMPARE(boundLines, 1);
    // The IMV errors tab: two mirrored bounds, four lines.
    QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(6).center());
    view = qobject_cast<QChartView*>(panel.tabs()->currentWidget());
    boundLines = 0;
    for (QAbstractSeries* s : view->chart()->series()) boundLines += s->property("bound").isValid();
    QCOMPARE(boundLines, 4);
    const QImage img = view->grab().toImage();
    if (qEnvironmentVariableIsSet("VIZIR_SAVE_VIEWS")) img.save(QStringLiteral("imv_errors_plot.png"));
    // The bound line's red is painted.
    bool red = false;
    for (int x = 0; x < img.width() && !red; ++x)
      for (int y = 0; y < img.height() && !red; ++y) red = img.pixelColor(x, y) == QColor(200, 30, 30);
    QVERIFY(red);
    const QString csv = tmp_.filePath("plots.csv");
    QVERIFY(panel.exportCsv(csv));
    const QList<QByteArray> header = test::readAll(csv).split('\n').first().split(',');
    QCOMPARE(header.size(), 34);
    QVERIFY(header.contains("bound_attitude_error_arcsec"));
    QVERIFY(header.contains("imv_trans_error_right_mm_s"));
  }

  void simulationRunsInTheWorkerAndCancels() {
    MissionDocument doc;
    ComputeController c(&doc);
    c.setAutoCompute(false);
    doc.undoStack()->push(new ReplaceMissionCommand(&doc, loadMission(test::demoMissionPath().toStdString()),
                                                    QStringLiteral("test")));
    QSignalSpy results(&c, &ComputeController::resultChanged);
    bool cancelled = false;
    connect(&c, &ComputeController::progressed, this, [&](double, const QString& stage) {
      if (!cancelled && stage.startsWith(QStringLiteral("simulation"))) {
        cancelled = true;
        c.cancel();
      }
    });
    c.compute();
    QTRY_VERIFY_WITH_TIMEOUT(cancelled, 60000);
    QTRY_VERIFY_WITH_TIMEOUT(!c.isBusy(), 30000);
    QTest::qWait(100);
    QCOMPARE(results.size(), 0);
    cancelled = true;  // no more cancelling: the next computation ends with the simulations
    c.compute();
    QVERIFY(results.wait(60000));
    QVERIFY(c.result()->routes[2].simulation);
  }
};

QTEST_MAIN(ClosedLoopPlotsTest)
#include "closed_loop_plots_test.moc"
