// Plots and the IMV heatmap of the demo mission: the series are the plan's samples (program
// angles in degrees, rates, residual IMV); CSV export has the columns and round-trips the
// numbers; PNG export writes a picture; the IMV field over the arrays follows 002 §4.3 for the
// alignment law (zero transverse IMV at the reference array's centre, required longitudinal IMV
// at its edges), its smear is coloured against 0.3 / 0.5 px; the views follow the time.
#include <QFile>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <QChartView>
#include <QValueAxis>
#include <cmath>

#include "core/mission/mission_json.hpp"
#include "tests/ui/ui_test_support.hpp"
#include "ui/imv/imv_arrows.hpp"
#include "ui/imv/imv_field.hpp"
#include "ui/imv/imv_view.hpp"
#include "ui/plots/plot_data.hpp"
#include "ui/plots/plots_panel.hpp"
#include "ui/worker/mission_computation.hpp"

using namespace vizir;
using namespace vizir::ui;

class PlotsImvTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  ComputeResultPtr demo_;

 private slots:
  void initTestCase() {
    test::isolateSettings(tmp_);
    demo_ = test::computeDemo();
    QVERIFY(demo_->errors.empty());
  }

  void seriesAreThePlansSamples() {
    const PlotData d = samplePlotData(*demo_, 0);
    QCOMPARE(d.route, 0);
    QCOMPARE(d.t_s.front(), 535.0);
    QCOMPARE(d.t_s.back(), 615.0);
    QCOMPARE(d.t_s.size(), size_t(161));  // 80 s at 0.5 s
    QCOMPARE(d.groups.size(), size_t(9));
    const RouteOutcome& o = demo_->routes[0];
    const GuidanceSample s = o.plan->sample(*o.guidance, 535.0);
    QCOMPARE(d.groups[0].series[0].name, QStringLiteral("roll_deg"));
    QCOMPARE(d.groups[0].series[0].values[0], s.angles.roll_rad * 180.0 / M_PI);
    // The track starts at its scenario pointing: roll -30, pitch 20 (deg).
    QVERIFY(std::abs(d.groups[0].series[0].values[0] + 30.0) < 1e-6);
    QVERIFY(std::abs(d.groups[0].series[1].values[0] - 20.0) < 1e-6);
    QCOMPARE(d.groups[1].series[2].values[10], o.plan->sample(*o.guidance, 540.0).w_cam_eci_rad_s.z() * 180.0 / M_PI);
    // Alignment law: transverse IMV at the centre is zero (to the track's interpolation).
    double worst = 0.0;
    for (double v : d.groups[3].series[1].values) worst = std::max(worst, std::abs(v));
    qInfo("alignment law: largest |Vz| at the reference array's centre %.3g mm/s", worst);
    QVERIFY(worst < 0.01);
    QCOMPARE(samplePlotData(*demo_, 7).route, -1);
  }

  void csvAndPngExport() {
    PlotsPanel panel;
    panel.resize(600, 400);
    panel.setResult(demo_);
    panel.setTime(720.0);  // inside route 1: the panel shows it
    QCOMPARE(panel.data().route, 1);
    QCOMPARE(panel.tabs()->count(), 9);  // 4 of the guidance, 5 of the closed loop
    const QString csv = tmp_.filePath("plots.csv"), png = tmp_.filePath("plots.png");
    QVERIFY(panel.exportCsv(csv));
    const QList<QByteArray> lines = test::readAll(csv).split('\n');
    QVERIFY(lines.first().startsWith("t_s,roll_deg,pitch_deg,yaw_deg,w_cam_eci_x_deg_s"));
    QCOMPARE(lines.first().split(',').size(), 34);  // 16 of the guidance, 18 of the closed loop
    QCOMPARE(lines.size(), static_cast<int>(panel.data().t_s.size()) + 2);  // + header + final newline
    QCOMPARE(lines[1].split(',')[1].toDouble(), panel.data().groups[0].series[0].values[0]);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QVERIFY(panel.exportPng(png));
    QImage img(png);
    QVERIFY(img.width() > 100 && img.height() > 100);
    // Every chart's time axis is the route's span (not from t = 0), its value axis the curves'.
    for (int i = 0; i < panel.tabs()->count(); ++i) {
      auto* view = qobject_cast<QChartView*>(panel.tabs()->widget(i));
      QVERIFY(view);
      const auto* x = qobject_cast<QValueAxis*>(view->chart()->axes(Qt::Horizontal).value(0));
      QVERIFY(x);
      QCOMPARE(x->min(), panel.data().t_s.front());
      QCOMPARE(x->max(), panel.data().t_s.back());
    }
    panel.setSelectedRoute(2);
    QCOMPARE(panel.data().route, 2);
  }

  void imvFieldOverEveryArray() {
    const ImvField f = imvFieldAt(*demo_, 575.0);  // route 0, alignment law
    QCOMPARE(f.route, 0);
    QCOMPARE(f.arrays.size(), size_t(3));
    QCOMPARE(f.arrays[0].name, QStringLiteral("pan"));
    QCOMPARE(f.arrays[0].cells.size(), size_t(kImvCellsPerArray));
    const ImvCell& mid = f.arrays[0].cells[kImvCellsPerArray / 2];  // the centre cell
    QVERIFY(mid.valid);
    QCOMPARE(mid.z_mm, 0.0);
    QVERIFY2(std::abs(mid.vz_mm_s) < 1e-3, qPrintable(QString::number(mid.vz_mm_s)));
    // The same residual as the plan's sample at the array centre.
    const RouteOutcome& o = demo_->routes[0];
    const GuidanceSample s = o.plan->sample(*o.guidance, 575.0);
    QVERIFY(std::abs(mid.dvx_mm_s - s.residual_centre.vx_m_s * 1e3) < 1e-9);
    // Smear = |Vx - V_line| m / V_line, 128 stages, V_line the line speed commanded to the
    // centre cell's zone (the only zone): the centre's own Vx, so no longitudinal smear there;
    // at the ends it is the edges' lag, as guidance.csv's smear_max_px counts it.
    QVERIFY(std::abs(mid.line_speed_mm_s - (50.0 + mid.dvx_mm_s)) < 1e-9);
    QVERIFY(mid.smear_long_px < 1e-9);
    const ImvCell& end = f.arrays[0].cells.back();
    QVERIFY(std::abs(end.smear_long_px - std::abs(end.dvx_mm_s - mid.dvx_mm_s) * 128 / mid.line_speed_mm_s) < 1e-9);
    qInfo("t = 575 s: max smear longitudinal %.3f px, transverse %.3f px", f.maxSmearLong_px(),
          f.maxSmearTrans_px());
    QCOMPARE(imvFieldAt(*demo_, 650.0).route, -1);  // between routes
    // Arrows: 7 cells an array, both ends and the centre among them; the centre's arrow is
    // along the columns only (zero transverse residual), pointing up for a positive dVx.
    const std::vector<ImvArrow> arrows = imvArrowSamples(f);
    QCOMPARE(arrows.size(), size_t(21));
    QCOMPARE(arrows[0].z_mm, f.arrays[0].cells.front().z_mm);
    QCOMPARE(arrows[6].z_mm, f.arrays[0].cells.back().z_mm);
    QCOMPARE(arrows[3].z_mm, 0.0);
    QCOMPARE(arrows[3].dvx_mm_s, mid.dvx_mm_s);
    const QPointF d = imvArrowOffset(arrows[3], 10.0);
    QVERIFY(std::abs(d.x()) < 1e-2);
    QCOMPARE(d.y(), -10.0 * mid.dvx_mm_s);
    qInfo("t = 575 s: pan array centre residual dVx %.4g mm/s, left end (%.4g, %.4g) mm/s", mid.dvx_mm_s,
          arrows[0].dvx_mm_s, arrows[0].vz_mm_s);
  }

  void heatmapColoursAndFollowsTime() {
    QCOMPARE(ImvView::smearColour(0.2), QColor(40, 170, 60));
    QCOMPARE(ImvView::smearColour(0.4), QColor(235, 170, 30));
    QCOMPARE(ImvView::smearColour(0.6), QColor(210, 40, 40));
    ImvView v;
    v.resize(520, 240);
    v.setResult(demo_);
    v.setTime(740.0);
    QCOMPARE(v.field().route, 1);
    v.setTime(950.0);
    QCOMPARE(v.field().route, 2);
    const QImage img = v.grab().toImage();
    img.save(tmp_.filePath("imv.png"));
    if (qEnvironmentVariableIsSet("VIZIR_SAVE_VIEWS")) img.save(QStringLiteral("imv_view.png"));
    // Cells are painted: the band's colour at the pan array's centre is one of the three.
    bool coloured = false;
    for (int x = 0; x < img.width(); ++x)
      for (int y = 0; y < img.height(); ++y) {
        const QColor c = img.pixelColor(x, y);
        coloured |= c == ImvView::smearColour(0.0) || c == ImvView::smearColour(0.4) ||
                    c == ImvView::smearColour(1.0);
      }
    QVERIFY(coloured);
  }
};

QTEST_MAIN(PlotsImvTest)
#include "plots_imv_test.moc"
