// The open mission as the GUI sees it: the plain vizir::Mission, the file it came from, and an
// undo stack whose clean state is the "modified" flag. Views read mission(); edits go through
// QUndoCommands pushed on undoStack() (see ReplaceMissionCommand), never by writing the data
// directly, so undo/redo and the modified marker stay right.
#pragma once

#include <QObject>
#include <QString>
#include <QUndoStack>
#include <optional>

#include "core/mission/mission.hpp"

namespace vizir::ui {

class MissionDocument : public QObject {
  Q_OBJECT

 public:
  explicit MissionDocument(QObject* parent = nullptr);

  const Mission& mission() const { return mission_; }
  /// Absolute path of the file, empty for a new, never saved document.
  const QString& path() const { return path_; }
  /// File name without directory and extension, "untitled" for a new document.
  QString displayName() const;
  bool isModified() const { return !undo_.isClean(); }
  QUndoStack* undoStack() { return &undo_; }

  /// Replaces everything by a default mission: no file, not modified, empty history.
  void newMission();
  /// Loads `path`; on any error throws (ScenarioError listing every problem) and leaves the
  /// document exactly as it was.
  void open(const QString& path);
  /// Writes the mission to `path` atomically, makes it the document's file, marks it clean.
  /// Throws std::runtime_error (or InputError) naming the path; nothing changes then.
  void saveAs(const QString& path);
  /// saveAs(path()); the document must have a path.
  void save();
  /// Takes `m` as the content of the document at `path` but marks it modified (not clean):
  /// used to recover an autosaved copy, which is newer than the file on disk.
  void adoptRecovered(const Mission& m, const QString& path);

  /// For undo commands only: sets the data and emits missionChanged.
  void setMissionData(const Mission& m);
  /// For undo commands only: sets the mission's "view" section (the 3D view's camera) and
  /// emits viewChanged, not missionChanged: nothing computed depends on the camera.
  void setViewData(const std::optional<ViewSpec>& view);

 signals:
  void missionChanged();
  void viewChanged();
  void pathChanged(const QString& path);
  void modifiedChanged(bool modified);

 private:
  void setPath(const QString& path);
  void replaceAll(const Mission& m, const QString& path);

  Mission mission_;
  QString path_;
  QUndoStack undo_;
};

}  // namespace vizir::ui
