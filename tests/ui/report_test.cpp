// File > Export Report (ui/report/report_writer): the window writes report.html, its pictures
// and report.pdf from its own computation, the routes' table holding core/planning/route_figures'
// figures; a route without an answer is in the table and in "Refused and warned" while the others
// are reported; a cancel writes nothing.
#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>
#include <atomic>

#include "core/mission/mission_json.hpp"
#include "core/planning/route_figures.hpp"
#include "core/util/progress.hpp"
#include "tests/ui/ui_test_support.hpp"
#include "ui/main_window/main_window.hpp"
#include "ui/report/report_writer.hpp"
#include "ui/worker/compute_controller.hpp"
#include "ui/worker/mission_computation.hpp"

using namespace vizir;
using namespace vizir::ui;

class ReportTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  test::RecordingPrompts::Log log_;

 private slots:
  void initTestCase() { test::isolateSettings(tmp_); }

  void windowWritesTheReportOfItsComputation() {
    MainWindowOptions o;
    o.persistLayout = false;
    o.autosave = false;
    o.recoveryDir = tmp_.filePath("recovery");
    MainWindow w(o);
    w.setPrompts(std::make_unique<test::RecordingPrompts>(&log_));
    w.computation()->setAutoCompute(false);
    QVERIFY(w.openFile(test::demoMissionPath()));
    w.computeNow();
    const QString dir = tmp_.filePath("report");
    QVERIFY(w.exportReportTo(dir));
    const QString html = QString::fromUtf8(test::readAll(dir + "/report.html"));
    const QByteArray pdf = test::readAll(dir + "/report.pdf");
    QVERIFY(pdf.startsWith("%PDF-"));
    const ComputeResultPtr r = w.computation()->result();
    const auto figures = routeFigures(r->mission, *r->computation);
    QCOMPARE(figures.size(), r->mission.routes.size());
    for (const RouteFigures& f : figures) {
      QVERIFY2(html.contains(QString::fromStdString(">" + f.name + "<")), f.name.c_str());
      // The table's smear is route_figures' at 3 digits.
      QVERIFY(html.contains(QString::asprintf(">%.3g</td>", f.guidance_smear_px)));
      QVERIFY(QFile::exists(dir + QStringLiteral("/route%1_map.png").arg(f.route_index)));
      QVERIFY(QFile::exists(dir + QStringLiteral("/route%1_imv_map.png").arg(f.route_index)));
    }
    // Every picture the page shows is beside it.
    const QRegularExpression img(QStringLiteral("<img src=\"([^\"]+)\""));
    int pictures = 0;
    for (auto it = img.globalMatch(html); it.hasNext(); ++pictures)
      QVERIFY(QFile::exists(dir + "/" + it.next().captured(1)));
    QVERIFY(pictures >= 3 * int(figures.size()));
  }

  void aRouteWithoutAnAnswerIsListedAndTheOthersReported() {
    Mission m = loadMission(test::demoMissionPath().toStdString());
    QVERIFY(m.routes.size() >= 2);
    for (LatLonDeg& p : m.routes[1].points_deg) p.lat_deg = -60.0;  // far out of reach of the pass
    const auto result = computeMission(m);
    const QString dir = tmp_.filePath("report_refused");
    writeReport(result, "demo.json", dir.toStdString(), ReportOptions{});
    const QString html = QString::fromUtf8(test::readAll(dir + "/report.html"));
    QVERIFY(html.contains(QStringLiteral("Refused and warned")));
    QVERIFY(html.contains(QStringLiteral("no answer")));
    QVERIFY(html.contains(QStringLiteral("/routes/1")));
    QVERIFY(QFile::exists(dir + "/route0_map.png"));
    QVERIFY(!QFile::exists(dir + "/route1_map.png"));
  }

  void cancelWritesNothing() {
    const auto result = test::computeDemo();
    const QString dir = tmp_.filePath("report_cancelled");
    std::atomic<bool> cancel{false};
    Progress progress;
    progress.cancel = &cancel;
    progress.report = [&](double, const std::string&) { cancel = true; };  // after the first step
    QVERIFY_THROWS_EXCEPTION(Cancelled, writeReport(result, "demo.json", dir.toStdString(), ReportOptions{}, progress));
    QVERIFY(QDir(dir).entryList(QDir::Files).isEmpty());
  }
};

QTEST_MAIN(ReportTest)
#include "report_test.moc"
