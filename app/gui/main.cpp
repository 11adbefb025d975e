// vizir [MISSION.json] [--screenshot FILE.png] [--at-time T_S] [--size WxH]
// Interactive: opens the main window (and the mission, reporting its errors in a dialog).
// --screenshot: batch; opens the mission (bad input: message on stderr, exit 2, no window),
// computes its guidance synchronously, sets the time (--at-time), lays the window out at
// --size, saves a PNG of the whole window (map in the centre) atomically and exits 0.
#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSize>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>

#include "ui/dialogs/user_prompts.hpp"
#include "ui/main_window/main_window.hpp"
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

}  // namespace

int main(int argc, char** argv) {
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
  parser.addOptions({shotOpt, timeOpt, sizeOpt});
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
  const bool batch = parser.isSet(shotOpt);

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
  if (atTime) w.setMissionTime(atTime);

  if (!batch) {
    w.show();
    return app.exec();
  }

  w.resize(*size);
  w.show();
  QApplication::processEvents();
  QApplication::processEvents();
  const QString out = parser.value(shotOpt);
  try {
    vizir::ui::saveWidgetPng(&w, out);
  } catch (const std::exception& e) {
    printErr(QStringLiteral("vizir: --screenshot: ") + QString::fromLocal8Bit(e.what()));
    return kExitBadInput;
  }
  return 0;
}
