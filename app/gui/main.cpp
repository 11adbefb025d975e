// vizir [MISSION.json] [--screenshot FILE.png] [--at-time T_S] [--size WxH] [--show-3d]
//       [--screenshot-3d FILE.png] [--bench-3d SECONDS] [--telemetry FILE]
// Interactive: opens the main window (and the mission, reporting its errors in a dialog).
// --screenshot: batch; opens the mission (bad input: message on stderr, exit 2, no window),
// computes its guidance synchronously, sets the time (--at-time), lays the window out at
// --size, saves a PNG of the whole window (map in the centre) atomically and exits 0.
// --telemetry opens a telemetry file (CSV, OEM, AEM) after the mission, as File > Open Telemetry
// does (in batch: waits for it; a bad file is reported on stderr, exit 2); the 3D view then shows
// it beside the simulation. --show-3d raises the 3D view's dock first; --screenshot-3d saves the 3D view's own frame.
// --bench-3d: plays the mission in the 3D view (at --size, default 1280x720) for SECONDS of
// wall time and prints the frames per second (bench_3d.cpp).
// --export DIR: batch; computes as --screenshot does and writes DIR/guidance.csv, sim.csv and
// summary.json from that computation (export_files.hpp), then exits (after the screenshots, if
// asked too).
// --report DIR [--monte-carlo N] [--seed S]: batch; computes as --export does and writes the
// reviewer's report DIR/report.html and DIR/report.pdf (ui/report/report_writer.hpp); vizir-cli
// report runs this.
// Batch runs without a display use the project's osmesa platform (OpenGL for the 3D view).
#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSize>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <optional>

#include "ui/dialogs/user_prompts.hpp"
#include "app/gui/bench_3d.hpp"
#include "app/gui/export_files.hpp"
#include "ui/worker/compute_controller.hpp"
#include "ui/main_window/main_window.hpp"
#include "ui/render/headless_platform.hpp"
#include "ui/telemetry/telemetry_feature.hpp"
#include "ui/telemetry/telemetry_session.hpp"
#include "ui/render/scene_renderer.hpp"
#include "ui/view3d/scene_view.hpp"
#include "ui/view3d/view3d_feature.hpp"
#include "ui/util/widget_snapshot.hpp"

#ifndef VIZIR_VERSION
#define VIZIR_VERSION "0"
#endif

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitFailure = 1;

void printErr(const QString& s) {
  std::fputs(qPrintable(s + QChar('\n')), stderr);
  std::fflush(stderr);
}

/// Batch mode: every error goes to stderr, every question gets the non-interactive answer.
class StderrPrompts : public vizir::ui::UserPrompts {
 public:
  void reportErrors(QWidget*, const QString& summary, const QStringList& lines) override {
    for (const auto& l : lines) printErr(l);
    if (lines.isEmpty()) printErr(summary);
  }
  void inform(QWidget*, const QString& summary, const QString& text) override {
    printErr(summary + QChar(' ') + text);
  }
  bool offerRecovery(QWidget*, const QString&, const QString&, const QDateTime&) override {
    return false;
  }
  SaveChoice askSaveChanges(QWidget*, const QString&) override { return SaveChoice::Discard; }
};

std::optional<QSize> parseSize(const QString& s) {
  static const QRegularExpression re(QStringLiteral("^(\\d{1,5})x(\\d{1,5})$"));
  const auto m = re.match(s);
  if (!m.hasMatch()) return std::nullopt;
  const QSize size(m.captured(1).toInt(), m.captured(2).toInt());
  if (size.width() < 64 || size.height() < 64 || size.width() > 16384 || size.height() > 16384)
    return std::nullopt;
  return size;
}

bool batchRequested(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    for (const char* opt : {"--screenshot", "--screenshot-3d", "--bench-3d", "--export", "--report"})
      if (std::strncmp(argv[i], opt, std::strlen(opt)) == 0) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (batchRequested(argc, argv) && !vizir::render::haveDisplay())
    vizir::render::selectOsmesaPlatformUnlessSet();
  vizir::render::prepareRenderEnvironment();
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("Vizir"));
  QApplication::setApplicationName(QStringLiteral("vizir"));
  QApplication::setApplicationDisplayName(QStringLiteral("Vizir"));
  QApplication::setApplicationVersion(QStringLiteral(VIZIR_VERSION));

  QCommandLineParser parser;
  parser.setApplicationDescription(
      QStringLiteral("Vizir: attitude guidance for scanning Earth-observation satellites."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(QStringLiteral("mission"), QStringLiteral("Mission file (JSON) to open."),
                               QStringLiteral("[MISSION.json]"));
  const QCommandLineOption shotOpt(QStringLiteral("screenshot"),
                                   QStringLiteral("Save a PNG of the main window to FILE and exit."),
                                   QStringLiteral("FILE.png"));
  const QCommandLineOption timeOpt(QStringLiteral("at-time"),
                                   QStringLiteral("Mission time to show, seconds from the epoch."),
                                   QStringLiteral("T_S"));
  const QCommandLineOption sizeOpt(QStringLiteral("size"),
                                   QStringLiteral("Window size for --screenshot [1280x800]."),
                                   QStringLiteral("WxH"), QStringLiteral("1280x800"));
  const QCommandLineOption show3dOpt(QStringLiteral("show-3d"),
                                     QStringLiteral("Raise the 3D view's dock (with --screenshot)."));
  const QCommandLineOption shot3dOpt(QStringLiteral("screenshot-3d"),
                                     QStringLiteral("Save a PNG of the 3D view's frame to FILE and exit."),
                                     QStringLiteral("FILE.png"));
  const QCommandLineOption bench3dOpt(QStringLiteral("bench-3d"),
                                      QStringLiteral("Play the mission in the 3D view for SECONDS and print frames/s."),
                                      QStringLiteral("SECONDS"));
  const QCommandLineOption telemetryOpt(QStringLiteral("telemetry"),
                                        QStringLiteral("Open a telemetry file (CSV, OEM, AEM) beside the mission."),
                                        QStringLiteral("FILE"));
  const QCommandLineOption exportOpt(
      QStringLiteral("export"),
      QStringLiteral("Write DIR/guidance.csv, DIR/sim.csv and DIR/summary.json from the window's "
                     "computation (as vizir-cli guidance and simulate --step 0.5 --summary) and exit."),
      QStringLiteral("DIR"));
  const QCommandLineOption reportOpt(
      QStringLiteral("report"),
      QStringLiteral("Write DIR/report.html and DIR/report.pdf of the window's computation and exit."),
      QStringLiteral("DIR"));
  const QCommandLineOption mcOpt(QStringLiteral("monte-carlo"),
                                 QStringLiteral("With --report: a Monte Carlo study of N runs in the report."),
                                 QStringLiteral("N"), QStringLiteral("0"));
  const QCommandLineOption seedOpt(QStringLiteral("seed"), QStringLiteral("With --monte-carlo: the base seed [1]."),
                                   QStringLiteral("S"), QStringLiteral("1"));
  parser.addOptions({shotOpt, timeOpt, sizeOpt, show3dOpt, shot3dOpt, bench3dOpt, telemetryOpt, exportOpt, reportOpt,
                     mcOpt, seedOpt});
  if (!parser.parse(QApplication::arguments())) {
    printErr(QStringLiteral("vizir: ") + parser.errorText());
    return kExitBadInput;
  }
  if (parser.isSet(QStringLiteral("help"))) parser.showHelp(0);
  if (parser.isSet(QStringLiteral("version"))) parser.showVersion();

  const QStringList pos = parser.positionalArguments();
  if (pos.size() > 1) {
    printErr(QStringLiteral("vizir: at most one mission file, got %1").arg(pos.size()));
    return kExitBadInput;
  }
  std::optional<double> atTime;
  if (parser.isSet(timeOpt)) {
    bool ok = false;
    const double t = parser.value(timeOpt).toDouble(&ok);
    if (!ok || !std::isfinite(t)) {
      printErr(QStringLiteral("vizir: --at-time: '%1' is not a number of seconds").arg(parser.value(timeOpt)));
      return kExitBadInput;
    }
    atTime = t;
  }
  const auto size = parseSize(parser.value(sizeOpt));
  if (!size) {
    printErr(QStringLiteral("vizir: --size: '%1' is not WxH (64..16384 pixels each)").arg(parser.value(sizeOpt)));
    return kExitBadInput;
  }
  if (parser.isSet(bench3dOpt)) {
    bool ok = false;
    const double seconds = parser.value(bench3dOpt).toDouble(&ok);
    if (!ok || !(seconds > 0.0 && seconds <= 3600.0) || pos.size() != 1) {
      printErr(QStringLiteral("vizir: --bench-3d SECONDS (0 < SECONDS <= 3600) needs one mission file"));
      return kExitBadInput;
    }
    const QSize benchSize = parser.isSet(sizeOpt) ? *size : QSize(1280, 720);
    return vizir::gui::runBench3d(pos.first(), seconds, benchSize, atTime);
  }
  const bool batch = parser.isSet(shotOpt) || parser.isSet(shot3dOpt) || parser.isSet(exportOpt) || parser.isSet(reportOpt);
  if (parser.isSet(exportOpt) && pos.size() != 1) {
    printErr(QStringLiteral("vizir: --export DIR needs one mission file"));
    return kExitBadInput;
  }
  if (parser.isSet(reportOpt) && pos.size() != 1) {
    printErr(QStringLiteral("vizir: --report DIR needs one mission file"));
    return kExitBadInput;
  }
  bool mc_ok = false, seed_ok = false;
  const long mc_runs = parser.value(mcOpt).toLong(&mc_ok);
  const unsigned long long seed = parser.value(seedOpt).toULongLong(&seed_ok);
  if (!mc_ok || mc_runs < 0 || mc_runs > 1000000 || !seed_ok) {
    printErr(QStringLiteral("vizir: --monte-carlo N (0..1000000) and --seed S (a whole number >= 0)"));
    return kExitBadInput;
  }

  vizir::ui::MainWindowOptions opts;
  // A screenshot must not depend on (or change) the user's saved layout and recovery files.
  opts.persistLayout = !batch;
  opts.autosave = !batch;
  vizir::ui::MainWindow w(opts);
  if (batch) w.setPrompts(std::make_unique<StderrPrompts>());

  if (!pos.isEmpty()) {
    if (!w.openFile(pos.first()) && batch) return kExitBadInput;
  } else if (!batch) {
    w.offerRecovery();
  }
  // A screenshot shows the computed routes: compute here, before the picture, not in the worker.
  if (batch && !pos.isEmpty()) w.computeNow();
  if (parser.isSet(exportOpt)) {
    const int status = vizir::gui::exportComputation(w.computation()->result(), pos.first(),
                                                     parser.value(exportOpt));
    if (status != 0 || (!parser.isSet(shotOpt) && !parser.isSet(shot3dOpt) && !parser.isSet(reportOpt))) return status;
  }
  if (parser.isSet(reportOpt)) {
    const int status = vizir::gui::exportReport(w.computation()->result(), pos.first(), parser.value(reportOpt),
                                                mc_runs, seed);
    if (status != 0 || (!parser.isSet(shotOpt) && !parser.isSet(shot3dOpt))) return status;
  }
  if (atTime) w.setMissionTime(atTime);
  if (parser.isSet(telemetryOpt)) {
    vizir::ui::TelemetryFeature* tm = w.telemetry();
    tm->openFile(parser.value(telemetryOpt));
    if (batch) {  // the replay is built on a worker thread: wait for it
      bool failed = false;
      QObject guard;  // the connection ends with this block
      QObject::connect(tm->session(), &vizir::ui::TelemetrySession::failed, &guard,
                       [&failed] { failed = true; });
      QElapsedTimer clock;
      clock.start();
      while (!failed && (!tm->session()->isLoaded() || tm->session()->isBusy()) && clock.elapsed() < 60000)
        QApplication::processEvents(QEventLoop::AllEvents, 20);
      if (failed) return kExitBadInput;  // the message went to stderr (StderrPrompts)
      if (!tm->session()->isLoaded()) {
        printErr(QStringLiteral("vizir: --telemetry: the replay was not ready within 60 s"));
        return kExitFailure;
      }
    }
  }

  if (!batch) {
    w.show();
    return app.exec();
  }

  vizir::ui::SceneView* view3d = w.view3d()->view();
  if (parser.isSet(show3dOpt) || parser.isSet(shot3dOpt)) w.view3d()->dock()->raise();
  w.resize(*size);
  w.show();
  QApplication::processEvents();
  QApplication::processEvents();
  if ((parser.isSet(show3dOpt) || parser.isSet(shot3dOpt)) && !pos.isEmpty() &&
      !view3d->waitForCompleteFrames(3, 30000))
    printErr(view3d->openGlAvailable()
                 ? QStringLiteral("vizir: the 3D view drew no frame within 30 s")
                 : QStringLiteral("vizir: no OpenGL on this platform: the 3D view is empty"));
  try {
    if (parser.isSet(shotOpt)) vizir::ui::saveWidgetPng(&w, parser.value(shotOpt));
    if (parser.isSet(shot3dOpt)) {
      if (view3d->image().isNull()) {
        printErr(QStringLiteral("vizir: --screenshot-3d: the 3D view has no frame (no mission, or no OpenGL)"));
        return kExitFailure;
      }
      vizir::ui::saveImagePng(view3d->image(), parser.value(shot3dOpt));
    }
  } catch (const std::exception& e) {
    printErr(QStringLiteral("vizir: --screenshot: ") + QString::fromLocal8Bit(e.what()));
    return kExitBadInput;
  }
  return 0;
}
