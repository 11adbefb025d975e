#include "ui/view3d/view3d_feature.hpp"

#include <QAction>
#include <QDockWidget>
#include <QMenu>

#include "ui/main_window/main_window.hpp"
#include "ui/telemetry/telemetry_feature.hpp"
#include "ui/telemetry/telemetry_session.hpp"
#include "ui/timeline/time_source.hpp"
#include "ui/view3d/scene_view.hpp"
#include "ui/worker/compute_controller.hpp"

namespace vizir::ui {

View3DFeature::View3DFeature(MainWindow* window, QMenu* viewMenu) : QObject(window) {
  view_ = new SceneView;
  dock_ = new QDockWidget(tr("3D view"), window);
  dock_->setObjectName(QStringLiteral("view3dDock"));
  dock_->setWidget(view_);
  window->addDockWidget(Qt::RightDockWidgetArea, dock_);
  // In the tab group beside the map (after "IMV maps"), so the map keeps its size.
  if (auto* imv = window->findChild<QDockWidget*>(QStringLiteral("imvMapsDock"))) {
    window->tabifyDockWidget(imv, dock_);
    if (auto* first = window->findChild<QDockWidget*>(QStringLiteral("missionDock"))) first->raise();
  }
  QAction* toggle = dock_->toggleViewAction();
  toggle->setShortcut(QKeySequence(Qt::ALT | Qt::Key_3));
  viewMenu->addAction(toggle);

  connect(window->timeSource(), &TimeSource::timeChanged, view_, &SceneView::setTime);
  connect(window->computation(), &ComputeController::resultChanged, view_, &SceneView::setResult);
  TelemetrySession* session = window->telemetry()->session();
  connect(session, &TelemetrySession::loaded, view_,
          [this, session] { view_->setTelemetry(session->replay()); });
}

}  // namespace vizir::ui
