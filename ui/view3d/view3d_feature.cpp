#include "ui/view3d/view3d_feature.hpp"

#include <QAction>
#include <QDockWidget>
#include <QEvent>
#include <QMenu>

#include "core/mission/mission_json.hpp"
#include "ui/document/commands/set_view_command.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/main_window/dock_action.hpp"
#include "ui/main_window/main_window.hpp"
#include "ui/telemetry/telemetry_feature.hpp"
#include "ui/telemetry/telemetry_session.hpp"
#include "ui/timeline/time_source.hpp"
#include "ui/view3d/scene_view.hpp"
#include "ui/worker/compute_controller.hpp"

namespace vizir::ui {

View3DFeature::View3DFeature(MainWindow* window, QMenu* viewMenu)
    : QObject(window), doc_(window->document()) {
  view_ = new SceneView;
  dock_ = new QDockWidget(tr("3D view"), window);
  dock_->setObjectName(QStringLiteral("view3dDock"));
  dock_->setWidget(view_);
  window->addDockWidget(Qt::BottomDockWidgetArea, dock_);
  // In the results' tab group under the map (after "IMV maps"), the plots staying in front.
  if (auto* imv = window->findChild<QDockWidget*>(QStringLiteral("imvMapsDock"))) {
    window->tabifyDockWidget(imv, dock_);
    if (auto* first = window->findChild<QDockWidget*>(QStringLiteral("plotsDock"))) first->raise();
  }
  viewMenu->addAction(showDockAction(dock_, QKeySequence(Qt::ALT | Qt::Key_3)));

  connect(window->timeSource(), &TimeSource::timeChanged, view_, &SceneView::setTime);
  connect(window->computation(), &ComputeController::resultChanged, view_, &SceneView::setResult);
  TelemetrySession* session = window->telemetry()->session();
  connect(session, &TelemetrySession::loaded, view_,
          [this, session] { view_->setTelemetry(session->replay()); });

  connect(doc_, &MissionDocument::missionChanged, this, &View3DFeature::takeMissionView);
  connect(doc_, &MissionDocument::viewChanged, this, &View3DFeature::takeMissionView);
  connect(view_, &SceneView::viewSettingsChanged, this, &View3DFeature::storeView);
  view_->installEventFilter(this);
  takeMissionView();
}

bool View3DFeature::eventFilter(QObject* watched, QEvent* event) {
  if (watched == view_ && event->type() == QEvent::MouseButtonPress) beginViewGesture();
  return QObject::eventFilter(watched, event);
}

void View3DFeature::takeMissionView() {
  const ViewSpec v = missionView(doc_->mission());
  if (viewAsSaved(view_->viewSettings()) == viewAsSaved(v)) return;
  applying_ = true;
  view_->setViewSettings(v);
  applying_ = false;
}

void View3DFeature::storeView() {
  if (applying_) return;
  const ViewSpec spec = viewAsSaved(view_->viewSettings());
  const auto& current = doc_->mission().view;
  if (current && *current == spec) return;
  // The view's own limits keep its camera valid; a camera the file could not load back is
  // not stored (the view shows it, the mission keeps the last valid one).
  Mission candidate = doc_->mission();
  candidate.view = spec;
  for (const std::string& e : validateMission(candidate, ""))
    if (e.find(": /view") != std::string::npos) return;
  const bool newKind = !current || current->kind != spec.kind;
  if (newKind || !sinceChange_.isValid() || sinceChange_.elapsed() > kGestureGapMs) beginViewGesture();
  sinceChange_.start();
  doc_->undoStack()->push(new SetViewCommand(doc_, spec, gesture_));
}

}  // namespace vizir::ui
