#include "ui/telemetry/telemetry_feature.hpp"

#include <QAction>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QProgressBar>
#include <QStatusBar>
#include <QStyle>
#include <QToolButton>

#include "core/simulation/plan_reference.hpp"
#include "core/telemetry/telemetry_file.hpp"
#include "core/time/time_scales.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/main_window/dock_action.hpp"
#include "ui/main_window/main_window.hpp"
#include "ui/telemetry/telemetry_dock.hpp"
#include "ui/telemetry/telemetry_session.hpp"
#include "ui/timeline/time_source.hpp"
#include "ui/worker/compute_controller.hpp"

namespace vizir::ui {

TelemetryFeature::TelemetryFeature(MainWindow* window, QMenu* fileMenu, QAction* before, QMenu* viewMenu)
    : QObject(window), window_(window), session_(new TelemetrySession(this)) {
  openAct_ = new QAction(tr("Open &Telemetry…"), this);
  openAct_->setObjectName(QStringLiteral("openTelemetryAction"));
  QStringList kinds;
  for (const TelemetryFileFormat& f : telemetryFileFormats()) kinds << QString::fromStdString(f.name);
  openAct_->setStatusTip(tr("Replay a telemetry file (%1) against the plan").arg(kinds.join(QStringLiteral(", "))));
  connect(openAct_, &QAction::triggered, this, &TelemetryFeature::open);
  fileMenu->insertAction(before, openAct_);

  widget_ = new TelemetryDockWidget(session_);
  dock_ = new QDockWidget(tr("Telemetry"), window);
  dock_->setObjectName(QStringLiteral("telemetryDock"));
  dock_->setWidget(widget_);
  window->addDockWidget(Qt::BottomDockWidgetArea, dock_);
  if (auto* plots = window->findChild<QDockWidget*>(QStringLiteral("plotsDock")))
    window->tabifyDockWidget(plots, dock_);  // a tab of the results under the map
  dock_->hide();  // shown when a file is loaded
  viewMenu->addAction(showDockAction(dock_));

  TimeSource* time = window->timeSource();
  connect(time, &TimeSource::timeChanged, this, [this](double t) {
    widget_->setTime(t);
    updateClock(t);
  });
  connect(window->computation(), &ComputeController::resultChanged, session_,
          [this](const ComputeResultPtr& r) { session_->setResult(r); });
  // Progress and cancel in the status bar while a file is read and replayed.
  progress_ = new QProgressBar(window);
  progress_->setObjectName(QStringLiteral("telemetryProgress"));
  progress_->setRange(0, 1000);
  progress_->setMaximumWidth(220);
  progress_->setTextVisible(true);
  progress_->hide();
  cancelButton_ = new QToolButton(window);
  cancelButton_->setObjectName(QStringLiteral("cancelTelemetryButton"));
  cancelButton_->setIcon(window->style()->standardIcon(QStyle::SP_BrowserStop));
  cancelButton_->setToolTip(tr("Stop reading the telemetry"));
  cancelButton_->hide();
  window->statusBar()->addPermanentWidget(progress_);
  window->statusBar()->addPermanentWidget(cancelButton_);
  connect(cancelButton_, &QToolButton::clicked, session_, &TelemetrySession::cancel);
  connect(session_, &TelemetrySession::busyChanged, this, [this](bool busy) {
    if (busy) {
      progress_->setValue(0);
      progress_->setFormat(tr("telemetry %p%"));
    }
    progress_->setVisible(busy);
    cancelButton_->setVisible(busy);
  });
  connect(session_, &TelemetrySession::progressed, this, [this](double f, const QString& stage) {
    progress_->setValue(static_cast<int>(f * 1000.0));
    progress_->setFormat(tr("telemetry: %1 %p%").arg(stage));
  });

  connect(session_, &TelemetrySession::loaded, this, [this] {
    dock_->show();
    if (session_->replay().get() != raisedFor_) {  // a new file, not new discrepancies
      raisedFor_ = session_->replay().get();
      dock_->raise();
    }
    updateClock(window_->timeSource()->time_s());
  });
  connect(session_, &TelemetrySession::failed, this, [this](const QString& summary, const QStringList& lines) {
    // The Messages dock gets the reader's own message (FILE:LINE: ..., as vizir-cli prints it).
    window_->log(summary);
    for (const QString& l : lines) window_->log(l);
    window_->prompts()->reportErrors(window_, summary, lines);
  });
  connect(session_, &TelemetrySession::cancelled, this, [this] {
    window_->log(tr("Telemetry %1: cancelled").arg(QFileInfo(loading_).fileName()));
  });
}

QString TelemetryFeature::fileFilter() {
  QStringList filters, all;
  for (const TelemetryFileFormat& f : telemetryFileFormats()) {
    QStringList patterns;
    for (const std::string& p : f.patterns) {
      patterns << QString::fromStdString(p);
      if (!all.contains(patterns.last())) all << patterns.last();
    }
    filters << QStringLiteral("%1 (%2)").arg(QString::fromStdString(f.name), patterns.join(QLatin1Char(' ')));
  }
  filters.prepend(tr("Telemetry (%1)").arg(all.join(QLatin1Char(' '))));
  filters << tr("All files (*)");
  return filters.join(QStringLiteral(";;"));
}

void TelemetryFeature::open() {
  const QString path = QFileDialog::getOpenFileName(window_, tr("Open Telemetry"), QString(), fileFilter());
  if (!path.isEmpty()) openFile(path);
}

void TelemetryFeature::openFile(const QString& path) {
  loading_ = path;
  window_->log(tr("Opening telemetry %1").arg(path));
  // Before the first computation the open mission's mount turns a camera attitude into the body's.
  session_->load(path, window_->computation()->result(), cameraFromBody(window_->document()->mission().camera));
}

void TelemetryFeature::updateClock(double t_s) {
  if (!session_->isLoaded() || !session_->replay()->epochUtc()) return;
  auto* label = window_->findChild<QLabel*>(QStringLiteral("timeLabel"));
  if (!label) return;
  const MissionClock clock(*session_->replay()->epochUtc());
  label->setText(tr("telemetry %1 UTC (t = %2 s)")
                     .arg(QString::fromStdString(formatUtcIso8601(clock.utc(t_s))))
                     .arg(t_s, 0, 'f', 3));
}

}  // namespace vizir::ui
