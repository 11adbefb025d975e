// Targets in the main window: File > Load Targets (GeoJSON)… (and the dock's button) replaces
// the mission's "targets" section as one undo step (core's reader: errors with the file and the
// feature's JSON pointer, in the Messages dock and a dialog); the "Targets" dock
// (targets_dock.hpp) lists them (priority editable, one undo step an edit) and the windows of the
// latest computation; Opportunities and Plan run in the TargetsSession's worker; a Plan's routes
// are added to the mission as ONE undo step and every target not planned is listed with its
// reason in the Messages dock; the verdicts colour the map's Targets layer (View > Map Layers);
// selecting a window moves the window's time there. MainWindow creates one after its telemetry
// feature (the one hook).
#pragma once

#include <QObject>

class QAction;
class QDockWidget;
class QMenu;

namespace vizir::ui {

class MainWindow;
class TargetsDockWidget;
class TargetsSession;

class TargetsFeature : public QObject {
  Q_OBJECT

 public:
  /// Adds the action to `fileMenu` before `before`, the dock and its toggle to `viewMenu`.
  TargetsFeature(MainWindow* window, QMenu* fileMenu, QAction* before, QMenu* viewMenu);

  TargetsSession* session() const { return session_; }
  TargetsDockWidget* dockWidget() const { return widget_; }
  QDockWidget* dock() const { return dock_; }
  QAction* loadAction() const { return loadAct_; }

 public slots:
  void load();  ///< the file dialog
  /// Replaces the mission's targets by those of `path`; reports and returns false on error,
  /// changing nothing.
  bool loadFile(const QString& path);
  void computeOpportunities(double t0_s, double t1_s);
  void plan(double t0_s, double t1_s);

 private:
  void missionChanged();
  void published();
  void applyPlan();

  MainWindow* window_;
  TargetsSession* session_;
  TargetsDockWidget* widget_;
  QDockWidget* dock_;
  QAction* loadAct_;
};

}  // namespace vizir::ui
