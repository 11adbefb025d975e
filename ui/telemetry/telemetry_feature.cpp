#include "ui/telemetry/telemetry_feature.hpp"

#include <QAction>
#include <QDockWidget>
#include <QFileDialog>
#include <QLabel>
#include <QMenu>

#include "core/simulation/plan_reference.hpp"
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
  openAct_->setStatusTip(tr("Replay a telemetry file (CSV, CCSDS OEM or AEM) against the plan"));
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
  connect(session_, &TelemetrySession::loaded, this, [this] {
    dock_->show();
    if (session_->replay().get() != raisedFor_) {  // a new file, not new discrepancies
      raisedFor_ = session_->replay().get();
      dock_->raise();
    }
    updateClock(window_->timeSource()->time_s());
  });
  connect(session_, &TelemetrySession::failed, this, [this](const QString& summary, const QStringList& lines) {
    window_->prompts()->reportErrors(window_, summary, lines);
  });
}

void TelemetryFeature::open() {
  const QString path = QFileDialog::getOpenFileName(window_, tr("Open Telemetry"), QString(),
                                                    tr("Telemetry (*.csv *.oem *.aem *.txt *.kvn);;All files (*)"));
  if (!path.isEmpty()) openFile(path);
}

void TelemetryFeature::openFile(const QString& path) {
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
