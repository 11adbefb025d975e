// File > Open Telemetry on the demo mission: telemetry synthesised from the computed guidance
// (route 0, no noise) gives a curve near zero in the Telemetry dock; the same telemetry with a
// known 60" attitude bias about body X shows 60"; a bad file is reported through the prompts;
// the status bar clock shows the telemetry's UTC; stateAt() carries the replayed state; an AEM of
// the camera (INSTRUMENT_1) goes through the mission's mount, and again through a new one.
#include <QDockWidget>
#include <QLabel>
#include <QLineSeries>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "core/io/csv_writer.hpp"
#include "core/mission/mission_json.hpp"
#include "core/simulation/plan_reference.hpp"
#include "core/telemetry/aem.hpp"
#include "core/telemetry/synthesizer.hpp"
#include "core/telemetry/telemetry_csv.hpp"
#include "tests/ui/ui_test_support.hpp"
#include "ui/main_window/main_window.hpp"
#include "ui/telemetry/telemetry_dock.hpp"
#include "ui/telemetry/telemetry_feature.hpp"
#include "ui/telemetry/telemetry_session.hpp"
#include "ui/timeline/time_source.hpp"
#include "ui/worker/compute_controller.hpp"
#include "ui/worker/mission_computation.hpp"

using namespace vizir;
using namespace vizir::ui;

class TelemetryDockTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  test::RecordingPrompts::Log log_;
  std::unique_ptr<MainWindow> w_;

  /// Route 0's guidance in body axes, rotated by `bias` (body_tm from body_plan), every 1 s.
  QString writeTelemetry(const QString& name, const Eigen::Quaterniond& bias,
                         std::vector<std::pair<double, double>> gaps_s = {}) {
    const ComputeResultPtr r = w_->computation()->result();
    const RouteOutcome& route = r->routes[0];
    const Eigen::Quaterniond mount = cameraFromBody(r->mission.camera);
    SynthOptions o;
    o.t0_s = route.t0_s;
    o.t1_s = route.t1_s;
    o.noise_position_m = o.noise_velocity_m_s = o.noise_attitude_arcsec = 0.0;
    o.gaps_s = std::move(gaps_s);
    auto truth = [&](double t) {
      const GuidanceSample g = route.plan->sample(*route.guidance, t);
      return TruthSample{std::make_pair(g.eci.r_m, g.eci.v_m_s), bias * mount.conjugate() * g.q_cam_from_eci};
    };
    const auto cal = parseUtcIso8601(r->mission.epoch_utc);
    const Telemetry tm = synthesizeTelemetry(truth, o, utcToJulianDate(*cal));
    const QString path = tmp_.filePath(name);
    test::writeText(path, QByteArray::fromStdString(telemetryCsvText(tm)));
    return path;
  }

  bool load(const QString& path) {
    QSignalSpy spy(w_->telemetry()->session(), &TelemetrySession::loaded);
    w_->telemetry()->openFile(path);
    return spy.wait(60000);
  }

  static std::pair<double, double> range(const QList<QPointF>& points) {
    double lo = 1e300, hi = -1e300;
    for (const QPointF& p : points) {
      lo = std::min(lo, p.y());
      hi = std::max(hi, p.y());
    }
    return {lo, hi};
  }

 private slots:
  void initTestCase() {
    test::isolateSettings(tmp_);
    MainWindowOptions o;
    o.persistLayout = false;
    o.autosave = false;
    w_ = std::make_unique<MainWindow>(o);
    w_->setPrompts(std::make_unique<test::RecordingPrompts>(&log_));
    QVERIFY(w_->openFile(test::demoMissionPath()));
    w_->computeNow();
    QVERIFY(w_->computation()->result() && w_->computation()->result()->routes[0].plan);
  }

  void noiseFreeTelemetryIsNearZero() {
    QVERIFY(load(writeTelemetry("plan_tm.csv", Eigen::Quaterniond::Identity())));
    const TelemetryDockWidget* dock = w_->telemetry()->dockWidget();
    QVERIFY(dock->attitudePoints().size() > 100);
    const auto att = range(dock->attitudePoints());
    const auto pos = range(dock->positionPoints());
    const auto rate = range(dock->ratePoints());
    qInfo("noise-free telemetry vs plan: attitude %.3g .. %.3g arcsec, rate <= %.3g deg/s, position <= %.3g m",
          att.first, att.second, rate.second, pos.second);
    QVERIFY(att.second < 0.5);
    QVERIFY(rate.second < 1e-3);
    QVERIFY(pos.second < 1.0);
    QVERIFY(w_->telemetry()->dock()->isVisibleTo(w_.get()));

    w_->timeSource()->setTime(570.0);
    const QString clock = w_->findChild<QLabel*>(QStringLiteral("timeLabel"))->text();
    QVERIFY2(clock.contains(QStringLiteral("UTC")) && clock.contains(QStringLiteral("570.000")), qPrintable(clock));
    const TelemetryViewState s = w_->telemetry()->session()->stateAt(570.0);
    QVERIFY(s.loaded && s.sample.has_attitude && s.sample.has_orbital_frame && s.sample.has_sky);
    QVERIFY(s.vs_plan.has_attitude && s.vs_plan.attitude_angle_rad < 1e-5);
  }

  void biasedTelemetryShowsTheBias() {
    const double bias_arcsec = 60.0;
    const Eigen::Quaterniond bias(Eigen::AngleAxisd(bias_arcsec * M_PI / (180.0 * 3600.0), Eigen::Vector3d::UnitX()));
    QVERIFY(load(writeTelemetry("biased_tm.csv", bias)));
    const auto att = range(w_->telemetry()->dockWidget()->attitudePoints());
    qInfo("telemetry with a 60\" bias vs plan: attitude %.4f .. %.4f arcsec", att.first, att.second);
    QVERIFY(std::abs(att.first - bias_arcsec) < 0.5);
    QVERIFY(std::abs(att.second - bias_arcsec) < 0.5);
  }

  void badFileIsReported() {
    QSignalSpy failed(w_->telemetry()->session(), &TelemetrySession::failed);
    const QString path = tmp_.filePath("bad_tm.csv");
    test::writeText(path, "t_s,r_eci_x_m\n1,nonsense\n");
    w_->telemetry()->openFile(path);
    QVERIFY(failed.wait(60000));
    QVERIFY(!log_.errorSummaries.isEmpty());
    QVERIFY(log_.errorSummaries.last().contains(QStringLiteral("bad_tm.csv")));
    QVERIFY(!log_.errorLines.isEmpty());
    // The previous telemetry stays.
    QVERIFY(w_->telemetry()->session()->path().endsWith(QStringLiteral("biased_tm.csv")));
  }

  void cameraAemGoesThroughTheMount() {
    // Route 0 of a mission whose camera is mounted 10 deg about X, as `guidance --format aem`.
    const ComputeResultPtr mounted =
        computeMission(loadMission(VIZIR_SOURCE_DIR "/tests/data/valid/mounted_camera.json"));
    const RouteOutcome& route = mounted->routes[0];
    std::vector<AemAttitude> att;
    for (double t : outputTimes(route.t0_s, route.t1_s, 1.0))
      att.push_back({t, route.plan->sample(*route.guidance, t).q_cam_from_eci});
    const QString path = tmp_.filePath("camera.aem");
    const auto epoch = utcToJulianDate(*parseUtcIso8601(mounted->mission.epoch_utc));
    test::writeText(path, QByteArray::fromStdString(aemText({att}, *epoch, "VIZIR", "INSTRUMENT_1", "camera")));
    auto maxAngle = [](const TelemetrySession& s) {
      double worst = 0.0;
      for (const Discrepancy& d : s.discrepancies())
        if (d.has_attitude) worst = std::max(worst, d.attitude_angle_rad);
      return worst * 180.0 / M_PI * 3600.0;
    };
    TelemetrySession session;
    QSignalSpy loaded(&session, &TelemetrySession::loaded), failed(&session, &TelemetrySession::failed);
    session.load(path, nullptr);  // no mission: the camera cannot become the body
    QVERIFY(failed.wait(60000));
    const QString why = failed.last().at(1).toStringList().join(QLatin1Char(' '));
    QVERIFY2(why.contains(QStringLiteral("camera.aem:11: REF_FRAME_B = INSTRUMENT_1 is the camera")), qPrintable(why));
    session.load(path, mounted);
    QVERIFY(loaded.wait(60000));
    const double through_mount = maxAngle(session);
    // The demo mission: the same route 0, the camera on the body axes. The replay is rebuilt:
    // the file's camera attitude is now the body's, and it still matches the plan.
    session.setResult(w_->computation()->result());
    QVERIFY(loaded.wait(60000));
    const double new_mount = maxAngle(session);
    qInfo("camera AEM vs plan: %.3g arcsec through the 10 deg mount, %.3g arcsec after a new mount",
          through_mount, new_mount);
    QVERIFY(!session.discrepancies().empty());
    QVERIFY(through_mount < 0.5);
    QVERIFY(new_mount < 0.5);
  }

  void aGapBreaksTheCurves() {
    const double t0 = w_->computation()->result()->routes[0].t0_s;
    QVERIFY(load(writeTelemetry("gap_tm.csv", Eigen::Quaterniond::Identity(), {{t0 + 30.0, t0 + 45.0}})));
    const TelemetryDockWidget* dock = w_->telemetry()->dockWidget();
    for (int k = 0; k < 3; ++k) QCOMPARE(dock->runCount(k), 2);  // before and after the gap
    for (const QPointF& p : dock->attitudePoints())  // nothing drawn inside the gap
      QVERIFY2(p.x() < t0 + 30.5 || p.x() > t0 + 44.5, qPrintable(QString::number(p.x())));
  }

  void cleanupTestCase() { w_.reset(); }
};

QTEST_MAIN(TelemetryDockTest)
#include "telemetry_dock_test.moc"
