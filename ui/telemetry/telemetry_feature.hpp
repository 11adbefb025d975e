// Telemetry in the main window (issue 8): File > Open Telemetry… (CSV, OEM, AEM; errors through
// the window's UserPrompts), the TelemetrySession that replays it off the GUI thread, the
// "Telemetry" dock (telemetry_dock.hpp) following the window's TimeSource and computation, and
// the status bar clock showing the telemetry's UTC while a file is loaded. MainWindow creates
// one after its computation (the one hook).
#pragma once

#include <QObject>

class QAction;
class QDockWidget;
class QMenu;

namespace vizir::ui {

class MainWindow;
class TelemetryDockWidget;
class TelemetrySession;

class TelemetryFeature : public QObject {
  Q_OBJECT

 public:
  /// Adds the action to `fileMenu` before `before`, the dock to the window and its toggle to `viewMenu`.
  TelemetryFeature(MainWindow* window, QMenu* fileMenu, QAction* before, QMenu* viewMenu);

  TelemetrySession* session() const { return session_; }
  TelemetryDockWidget* dockWidget() const { return widget_; }
  QDockWidget* dock() const { return dock_; }
  QAction* openAction() const { return openAct_; }

 public slots:
  void open();                           ///< the file dialog
  void openFile(const QString& path);    ///< starts loading; loaded()/failed() of the session follow

 private:
  void updateClock(double t_s);

  MainWindow* window_;
  TelemetrySession* session_;
  TelemetryDockWidget* widget_;
  QDockWidget* dock_;
  QAction* openAct_;
  const void* raisedFor_ = nullptr;  ///< the replay the dock was last brought to the front for
};

}  // namespace vizir::ui
