// The 3D view in the main window (issue 7): the "3D view" dock holding a SceneView that follows
// the window's time and computation, and shows a loaded telemetry beside the simulation
// (issue 8). MainWindow creates one after its telemetry feature (the one hook).
#pragma once

#include <QObject>

class QDockWidget;
class QMenu;

namespace vizir::ui {

class MainWindow;
class SceneView;

class View3DFeature : public QObject {
  Q_OBJECT

 public:
  View3DFeature(MainWindow* window, QMenu* viewMenu);

  SceneView* view() const { return view_; }
  QDockWidget* dock() const { return dock_; }

 private:
  SceneView* view_;
  QDockWidget* dock_;
};

}  // namespace vizir::ui
