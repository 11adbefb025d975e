// The 3D view in the main window: the "3D view" dock holding a SceneView that follows
// the window's time and computation, and shows a loaded telemetry beside the simulation
// The camera is part of the mission (its "view" section): an opened or changed
// mission sets the view's camera, and the user's camera changes go into the document as undo
// steps, one a gesture (a drag, a burst of wheel steps, a change of kind). MainWindow creates
// one after its telemetry feature (the one hook).
#pragma once

#include <QElapsedTimer>
#include <QObject>

class QDockWidget;
class QMenu;

namespace vizir::ui {

class MainWindow;
class MissionDocument;
class SceneView;

class View3DFeature : public QObject {
  Q_OBJECT

 public:
  /// View changes further apart than this are separate undo steps.
  static constexpr int kGestureGapMs = 1000;

  View3DFeature(MainWindow* window, QMenu* viewMenu);

  SceneView* view() const { return view_; }
  QDockWidget* dock() const { return dock_; }
  /// The next camera change starts a new undo step (a mouse press on the view does this).
  void beginViewGesture() { ++gesture_; }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void takeMissionView();
  void storeView();

  SceneView* view_;
  QDockWidget* dock_;
  MissionDocument* doc_;
  bool applying_ = false;  ///< the view is being set from the mission: not a user change
  quint64 gesture_ = 0;
  QElapsedTimer sinceChange_;
};

}  // namespace vizir::ui
