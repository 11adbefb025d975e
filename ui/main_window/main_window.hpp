// The application window: File (New, Open, Open Recent, Save, Save As, GeoJSON import/export,
// Quit), Edit (undo, redo), Routes (draw tools), Compute, View (docks, map layers, tool bars),
// Help; the map in the centre; on the right the planning docks (mission summary, selected route,
// parameter forms) over the messages, under the map the results (plots, image motion, IMV maps,
// 3D view, telemetry, targets), the timeline along the bottom; a status bar with the file (or, while a drawing
// tool is active, what a click and the keys do), the computation's progress and a cancel button,
// the cursor's lat/lon and the mission time. The first window fills the screen; later ones
// restore the saved layout. Owns the document, its Autosaver, the computation controller and the
// one TimeSource every view follows.
#pragma once

#include <QMainWindow>
#include <memory>
#include <optional>

#include "ui/dialogs/user_prompts.hpp"

class QAction;
class QDockWidget;
class QLabel;
class QMenu;
class QPlainTextEdit;
class QProgressBar;
class QToolButton;
class QSettings;
class QToolBar;

namespace vizir::ui {

class Autosaver;
class ComputeController;
class MapModel;
class MapRouteEditor;
class MapWidget;
class ImvView;
class MissionFormPanel;
class PlotsPanel;
class MissionDocument;
class RoutePanel;
class TargetsFeature;
class TelemetryFeature;
class View3DFeature;
class TimeSource;
class TimelineWidget;
class MissionSummaryPanel;
class RecentFiles;

struct MainWindowOptions {
  bool persistLayout = true;  ///< restore geometry and docks from QSettings, save them on close
  bool autosave = true;       ///< write recovery files and offer them when opening
  QString recoveryDir;        ///< empty: Autosaver::defaultRecoveryDir()
};

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(MainWindowOptions options = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Replaces the dialogs (errors, questions); tests and batch mode pass their own.
  void setPrompts(std::unique_ptr<UserPrompts> prompts);
  UserPrompts* prompts() const { return prompts_.get(); }
  /// File > Open Telemetry…, the Telemetry dock and its session (ui/telemetry).
  TelemetryFeature* telemetry() const { return telemetry_; }
  View3DFeature* view3d() const { return view3d_; }
  /// File > Load Targets…, the Targets dock, opportunities and plan (ui/targets).
  TargetsFeature* targets() const { return targets_; }

  MissionDocument* document() const { return doc_; }
  MissionSummaryPanel* summaryPanel() const { return summary_; }
  RecentFiles* recentFiles() const { return recent_.get(); }
  Autosaver* autosaver() const { return autosaver_; }
  QMenu* recentMenu() const { return recentMenu_; }
  QAction* redoAction() const { return redoAct_; }
  QAction* saveAsAction() const { return saveAsAct_; }
  MapWidget* mapWidget() const { return map_; }
  MapModel* mapModel() const { return mapModel_; }
  MapRouteEditor* routeEditor() const { return editor_; }
  ComputeController* computation() const { return compute_; }
  TimeSource* timeSource() const { return time_; }
  RoutePanel* routePanel() const { return routePanel_; }
  PlotsPanel* plotsPanel() const { return plots_; }
  ImvView* imvView() const { return imv_; }
  MissionFormPanel* missionForms() const { return forms_; }
  QPlainTextEdit* messages() const { return messages_; }
  /// Appends a time-stamped line to the Messages dock.
  void log(const QString& line);
  /// The tool bar's action that draws routes of `kind` (nullopt: the select tool).
  QAction* drawAction(std::optional<int> kind) const;

  /// Loads `path` into the document (the caller has dealt with unsaved changes). On error the
  /// prompts report every message and the old mission stays. Offers a newer autosave.
  bool openFile(const QString& path);
  /// Saves to `path` (Save As without the dialog). Reports and returns false on failure.
  bool saveTo(const QString& path);
  /// Startup check for the document's (or the untitled) recovery file; true if recovered.
  bool offerRecovery();
  /// Mission time shown in the status bar (seconds from the epoch); nullopt hides it.
  void setMissionTime(std::optional<double> t_s);
  std::optional<double> missionTime() const { return missionTime_; }

 public slots:
  void newMission();
  void open();
  bool save();
  bool saveAs();
  void about();
  /// Computes the mission on this thread and shows the result (batch screenshots).
  void computeNow();
  void importGeoJson();
  void exportGeoJson();
  /// Appends the routes of a GeoJSON file (one undoable command). Reports and returns false on
  /// error, changing nothing.
  bool importGeoJsonFile(const QString& path);
  bool exportGeoJsonFile(const QString& path);
  void exportReport();
  /// File > Export Report into `dir` (ui/report/report_writer) with a cancellable progress
  /// dialog; reports and returns false on error or cancel.
  bool exportReportTo(const QString& dir);

 protected:
  void closeEvent(QCloseEvent* event) override;
  bool event(QEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;

 private:
  void createActions();
  void createMenus();
  void createDocks();
  void createStatusBar();
  void createRouteTools();
  void createComputation();
  void rebuildRecentMenu();
  void openRecent(const QString& path);
  /// Asks about unsaved changes; false when the user cancels.
  bool maybeSave();
  void updateTitle();
  void updateFileLabel();
  /// True when a saved layout of this version was applied.
  bool restoreLayout();
  void saveLayout();
  /// The default docks' sizes for the window's size (until the user arranges them).
  void applyDefaultDockSizes();

  MainWindowOptions options_;
  bool layoutRestored_ = false;
  bool userArranged_ = false;
  std::unique_ptr<UserPrompts> prompts_;
  MissionDocument* doc_;
  Autosaver* autosaver_ = nullptr;
  std::unique_ptr<RecentFiles> recent_;
  MissionSummaryPanel* summary_;
  QDockWidget* messagesDock_ = nullptr;
  QPlainTextEdit* messages_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* fileMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  TelemetryFeature* telemetry_ = nullptr;
  View3DFeature* view3d_ = nullptr;
  TargetsFeature* targets_ = nullptr;
  QLabel* fileLabel_ = nullptr;
  QLabel* hintLabel_ = nullptr;
  QLabel* cursorLabel_ = nullptr;
  QLabel* timeLabel_ = nullptr;
  std::optional<double> missionTime_;

  QAction* newAct_ = nullptr;
  QAction* openAct_ = nullptr;
  QAction* saveAct_ = nullptr;
  QAction* saveAsAct_ = nullptr;
  QAction* quitAct_ = nullptr;
  QAction* undoAct_ = nullptr;
  QAction* redoAct_ = nullptr;
  QAction* aboutAct_ = nullptr;
  QToolBar* fileToolBar_ = nullptr;
  QToolBar* routeToolBar_ = nullptr;
  QList<QAction*> drawActs_;  ///< select, then one per RouteKind
  QAction* computeAct_ = nullptr;
  QAction* cancelAct_ = nullptr;
  QAction* autoComputeAct_ = nullptr;
  QAction* importAct_ = nullptr;
  QAction* exportAct_ = nullptr;

  TimeSource* time_ = nullptr;
  ComputeController* compute_ = nullptr;
  MapModel* mapModel_ = nullptr;
  MapRouteEditor* editor_ = nullptr;
  MapWidget* map_ = nullptr;
  RoutePanel* routePanel_ = nullptr;
  TimelineWidget* timeline_ = nullptr;
  PlotsPanel* plots_ = nullptr;
  ImvView* imv_ = nullptr;
  MissionFormPanel* forms_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QToolButton* cancelButton_ = nullptr;
};

}  // namespace vizir::ui
