// File > Open Telemetry: the dialog's filter lists every format the
// core's readTelemetryFile reads (the CLI's entry point); a telemetry CSV, a CCSDS OEM and a
// CCSDS AEM (KVN) of the demo's route 0 all load through it; a long file (a day at 1 Hz) shows a
// progress bar with a cancel button while it loads, with progress rising to 1; cancelling keeps
// the telemetry that was there; a refused CCSDS file puts the reader's own FILE:LINE message
// (what vizir-cli prints) in the Messages dock. No timing assertions.
#include <QFileInfo>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QToolButton>
#include <QtTest>

#include "core/earth/constants.hpp"
#include "core/io/csv_writer.hpp"
#include "core/frames/orbital_frame.hpp"
#include "core/orbit/kepler_ephemeris.hpp"
#include "core/orbit/keplerian_elements.hpp"
#include "core/simulation/plan_reference.hpp"
#include "core/telemetry/aem.hpp"
#include "core/telemetry/oem.hpp"
#include "core/telemetry/synthesizer.hpp"
#include "core/telemetry/telemetry_csv.hpp"
#include "core/telemetry/telemetry_file.hpp"
#include "core/util/errors.hpp"
#include "tests/ui/ui_test_support.hpp"
#include "ui/main_window/main_window.hpp"
#include "ui/telemetry/telemetry_feature.hpp"
#include "ui/telemetry/telemetry_session.hpp"
#include "ui/worker/compute_controller.hpp"
#include "ui/worker/mission_computation.hpp"

using namespace vizir;
using namespace vizir::ui;

class TelemetryOpenTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  test::RecordingPrompts::Log log_;
  std::unique_ptr<MainWindow> w_;
  JulianDate2 epoch_{};

  TelemetrySession* session() const { return w_->telemetry()->session(); }

  /// Route 0 of the demo's guidance every second: positions (OEM), camera attitudes (AEM).
  std::vector<OemState> states() const {
    const RouteOutcome& route = w_->computation()->result()->routes[0];
    std::vector<OemState> out;
    for (double t : outputTimes(route.t0_s, route.t1_s, 1.0))
      out.push_back({t, route.plan->sample(*route.guidance, t).eci});
    return out;
  }
  std::vector<AemAttitude> attitudes() const {
    const RouteOutcome& route = w_->computation()->result()->routes[0];
    std::vector<AemAttitude> out;
    for (double t : outputTimes(route.t0_s, route.t1_s, 1.0))
      out.push_back({t, route.plan->sample(*route.guidance, t).q_cam_from_eci});
    return out;
  }

  /// `days` of 1 Hz telemetry (orbit and body on the orbital frame) from the mission's epoch.
  QString longFile(int days) {
    const QString path = tmp_.filePath(QStringLiteral("day_%1.csv").arg(days));
    if (QFileInfo::exists(path)) return path;
    const KeplerEphemeris orbit(
        stateFromElements(KeplerianElements{6978137.0, 0.001, 97.8 * kDegToRad, 1.0, 0.5, 0.2}, kEarthMu_m3_s2),
        0.0, kEarthMu_m3_s2);
    SynthOptions o;
    o.t1_s = 86400.0 * days;
    const Telemetry tm = synthesizeTelemetry(
        [&](double t) {
          const StateEci s = orbit.stateAt(t);
          return TruthSample{std::make_pair(s.r_m, s.v_m_s), Eigen::Quaterniond(R_orbital_from_frame(s.r_m, s.v_m_s))};
        },
        o, epoch_);
    test::writeText(path, QByteArray::fromStdString(telemetryCsvText(tm)));
    return path;
  }

  bool load(const QString& path) {
    QSignalSpy loaded(session(), &TelemetrySession::loaded);
    w_->telemetry()->openFile(path);
    return loaded.wait(120000);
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
    epoch_ = *utcToJulianDate(*parseUtcIso8601(w_->computation()->result()->mission.epoch_utc));
  }

  void filterListsEveryCoreFormat() {
    const QString filter = TelemetryFeature::fileFilter();
    const QStringList entries = filter.split(QStringLiteral(";;"));
    QVERIFY(entries.size() >= int(telemetryFileFormats().size()) + 2);  // all together, each, all files
    QVERIFY(entries.last().contains(QStringLiteral("(*)")));
    for (const TelemetryFileFormat& f : telemetryFileFormats()) {
      QVERIFY2(filter.contains(QString::fromStdString(f.name)), qPrintable(filter));
      for (const std::string& p : f.patterns)  // in the first, combined entry too
        QVERIFY2(entries.first().contains(QString::fromStdString(p)), qPrintable(entries.first()));
    }
  }

  void everyFormatLoads() {
    const QString oem = tmp_.filePath(QStringLiteral("route0.oem"));
    const QString aem = tmp_.filePath(QStringLiteral("route0.aem"));
    const QString csv = tmp_.filePath(QStringLiteral("route0.csv"));
    test::writeText(oem, QByteArray::fromStdString(oemText(states(), epoch_, "VIZIR")));
    test::writeText(aem, QByteArray::fromStdString(aemText({attitudes()}, epoch_, "VIZIR", "INSTRUMENT_1", "camera")));
    Telemetry tm;
    tm.epoch_utc = epoch_;
    const Eigen::Quaterniond mount = cameraFromBody(w_->computation()->result()->mission.camera);
    for (const OemState& s : states()) {
      TelemetrySample x;
      x.t_s = s.t_s;
      x.has_position = x.has_velocity = true;
      x.r_eci_m = s.state.r_m;
      x.v_eci_m_s = s.state.v_m_s;
      tm.samples.push_back(x);
    }
    const std::vector<AemAttitude> att = attitudes();
    for (size_t i = 0; i < att.size(); ++i) {
      tm.samples[i].has_attitude = true;
      tm.samples[i].q_body_from_eci = mount.conjugate() * att[i].q_frame_from_eci;
    }
    test::writeText(csv, QByteArray::fromStdString(telemetryCsvText(tm)));
    for (const QString& path : {oem, aem, csv}) {
      QVERIFY2(load(path), qPrintable(path));
      QCOMPARE(session()->path(), path);
      const TelemetryViewState s = session()->stateAt(att[att.size() / 2].t_s);
      // The OEM has positions only, the AEM attitudes only, the CSV both; each matches the plan.
      const bool pos = path != aem, ori = path != oem;
      QCOMPARE(s.sample.has_position, pos);
      QCOMPARE(s.sample.has_attitude, ori);
      if (pos) QVERIFY2(s.vs_plan.position_difference_m < 1.0, qPrintable(QString::number(s.vs_plan.position_difference_m)));
      if (ori) QVERIFY(s.vs_plan.attitude_angle_rad < 1e-5);
    }
  }

  void longFileShowsProgressAndLoads() {
    const QString path = longFile(1);
    QSignalSpy progressed(session(), &TelemetrySession::progressed);
    QSignalSpy loaded(session(), &TelemetrySession::loaded);
    w_->telemetry()->openFile(path);
    QVERIFY(session()->isBusy());
    QVERIFY(w_->telemetry()->progressBar()->isVisibleTo(w_.get()));
    QVERIFY(w_->telemetry()->cancelButton()->isVisibleTo(w_.get()));
    QVERIFY(loaded.wait(120000));
    QVERIFY(!w_->telemetry()->progressBar()->isVisibleTo(w_.get()));
    QVERIFY(!w_->telemetry()->cancelButton()->isVisibleTo(w_.get()));
    QCOMPARE(session()->path(), path);
    QVERIFY2(progressed.size() >= 10, qPrintable(QString::number(progressed.size())));  // reading, the build's stages, ...
    double last = -1.0;
    QStringList stages;
    for (const QList<QVariant>& p : progressed) {
      const double f = p.at(0).toDouble();
      QVERIFY2(f >= last && f <= 1.0, qPrintable(QString("%1 after %2").arg(f).arg(last)));
      last = f;
      if (!stages.contains(p.at(1).toString())) stages << p.at(1).toString();
    }
    QCOMPARE(last, 1.0);
    for (const char* stage : {"reading", "positions", "attitudes", "against the plan"})
      QVERIFY2(stages.contains(QLatin1String(stage)), qPrintable(stages.join(QLatin1Char(','))));
    QVERIFY(session()->replay()->t1_s() - session()->replay()->t0_s() >= 86400.0);
  }

  void cancelKeepsThePreviousTelemetry() {
    const QString before = session()->path();
    QVERIFY(!before.isEmpty());
    QSignalSpy cancelled(session(), &TelemetrySession::cancelled);
    QSignalSpy loaded(session(), &TelemetrySession::loaded);
    // Cancelled before its result reaches the window (the click comes before the event loop
    // runs again), however fast the load is.
    w_->telemetry()->openFile(tmp_.filePath(QStringLiteral("route0.oem")));
    w_->telemetry()->cancelButton()->click();
    QVERIFY(cancelled.wait(120000));
    QCOMPARE(loaded.size(), 0);
    QCOMPARE(session()->path(), before);
    QVERIFY(!w_->telemetry()->progressBar()->isVisibleTo(w_.get()));
    QVERIFY(w_->messages()->toPlainText().contains(QStringLiteral("route0.oem: cancelled")));
  }

  void refusedCcsdsFileShowsTheCliMessage() {
    // A valid OEM of route 0 with the centre body changed: refused by the reader.
    std::string text = oemText(states(), epoch_, "VIZIR");
    const std::string earth = "CENTER_NAME = EARTH";
    QVERIFY(text.find(earth) != std::string::npos);
    text.replace(text.find(earth), earth.size(), "CENTER_NAME = MARS");
    const QString path = tmp_.filePath(QStringLiteral("mars.oem"));
    test::writeText(path, QByteArray::fromStdString(text));
    std::string expected;  // what vizir-cli replay prints: the InputError's text
    try {
      readTelemetryFile(path.toStdString(), epoch_);
    } catch (const InputError& e) {
      expected = e.what();
    }
    QVERIFY2(QRegularExpression(QStringLiteral("mars\\.oem:\\d+: .*CENTER_NAME")).match(QString::fromStdString(expected)).hasMatch(),
             expected.c_str());
    QSignalSpy failed(session(), &TelemetrySession::failed);
    w_->telemetry()->openFile(path);
    QVERIFY(failed.wait(60000));
    QVERIFY2(w_->messages()->toPlainText().contains(QString::fromStdString(expected)),
             qPrintable(w_->messages()->toPlainText()));
    QVERIFY(log_.errorLines.contains(QString::fromStdString(expected)));
  }

  void cleanupTestCase() { w_.reset(); }
};

QTEST_MAIN(TelemetryOpenTest)
#include "telemetry_open_test.moc"
