// Telemetry in the main window: File > Open Telemetry… (every format the core's
// readTelemetryFile reads, the CLI's entry point: the dialog's filter comes from its
// telemetryFileFormats(); errors through the window's UserPrompts and, word for word as the CLI
// prints them, in the Messages dock), the TelemetrySession that replays it off the GUI thread
// (progress bar and cancel button in the status bar while it works), the
// "Telemetry" dock (telemetry_dock.hpp) following the window's TimeSource and computation, and
// the status bar clock showing the telemetry's UTC while a file is loaded. MainWindow creates
// one after its computation (the one hook).
#pragma once

#include <QObject>

class QAction;
class QDockWidget;
class QMenu;
class QProgressBar;
class QToolButton;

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
  QProgressBar* progressBar() const { return progress_; }
  QToolButton* cancelButton() const { return cancelButton_; }
  /// The file dialog's filter: every format of telemetryFileFormats(), all of them together
  /// first, then "All files".
  static QString fileFilter();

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
  QProgressBar* progress_;
  QToolButton* cancelButton_;
  QString loading_;  ///< the file last asked for
  const void* raisedFor_ = nullptr;  ///< the replay the dock was last brought to the front for
};

}  // namespace vizir::ui
