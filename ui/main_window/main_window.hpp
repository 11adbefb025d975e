// The application window: File (New, Open, Open Recent, Save, Save As, Quit), View (docks and
// tool bars), Help; the mission summary as central view for now (the map and the 3D view will
// take the centre, the summary moving to a dock); a Messages dock; a status bar with the file,
// the cursor's lat/lon and the mission time. Owns the MissionDocument and its Autosaver.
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
class QSettings;
class QToolBar;

namespace vizir::ui {

class Autosaver;
class MissionDocument;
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

  MissionDocument* document() const { return doc_; }
  MissionSummaryPanel* summaryPanel() const { return summary_; }
  RecentFiles* recentFiles() const { return recent_.get(); }
  Autosaver* autosaver() const { return autosaver_; }
  QMenu* recentMenu() const { return recentMenu_; }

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

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void createActions();
  void createMenus();
  void createDocks();
  void createStatusBar();
  void rebuildRecentMenu();
  void openRecent(const QString& path);
  /// Asks about unsaved changes; false when the user cancels.
  bool maybeSave();
  void updateTitle();
  void updateFileLabel();
  void log(const QString& line);
  void restoreLayout();
  void saveLayout();

  MainWindowOptions options_;
  std::unique_ptr<UserPrompts> prompts_;
  MissionDocument* doc_;
  Autosaver* autosaver_ = nullptr;
  std::unique_ptr<RecentFiles> recent_;
  MissionSummaryPanel* summary_;
  QDockWidget* messagesDock_ = nullptr;
  QPlainTextEdit* messages_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QLabel* fileLabel_ = nullptr;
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
};

}  // namespace vizir::ui
