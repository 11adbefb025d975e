#include "ui/document/mission_document.hpp"

#include <QFileInfo>

#include "core/mission/mission_json.hpp"

namespace vizir::ui {

MissionDocument::MissionDocument(QObject* parent) : QObject(parent) {
  connect(&undo_, &QUndoStack::cleanChanged, this,
          [this](bool clean) { emit modifiedChanged(!clean); });
}

QString MissionDocument::displayName() const {
  return path_.isEmpty() ? QStringLiteral("untitled") : QFileInfo(path_).completeBaseName();
}

void MissionDocument::newMission() { replaceAll(Mission{}, QString()); }

void MissionDocument::open(const QString& path) {
  const QString abs = QFileInfo(path).absoluteFilePath();
  Mission m = loadMission(abs.toStdString());  // throws before anything changes
  replaceAll(m, abs);
}

void MissionDocument::saveAs(const QString& path) {
  const QString abs = QFileInfo(path).absoluteFilePath();
  saveMission(mission_, abs.toStdString());  // throws before anything changes
  setPath(abs);
  undo_.setClean();
}

void MissionDocument::save() { saveAs(path_); }

void MissionDocument::adoptRecovered(const Mission& m, const QString& path) {
  replaceAll(m, path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath());
  undo_.resetClean();  // no state of the history matches the file on disk
}

void MissionDocument::setMissionData(const Mission& m) {
  mission_ = m;
  emit missionChanged();
}

void MissionDocument::setViewData(const std::optional<ViewSpec>& view) {
  mission_.view = view;
  emit viewChanged();
}

void MissionDocument::setPath(const QString& path) {
  if (path == path_) return;
  path_ = path;
  emit pathChanged(path_);
}

void MissionDocument::replaceAll(const Mission& m, const QString& path) {
  undo_.clear();
  undo_.setClean();  // clear() returns early on an empty stack, keeping a resetClean() state
  mission_ = m;
  setPath(path);
  emit missionChanged();
}

}  // namespace vizir::ui
