#include "ui/document/autosaver.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>
#include <exception>
#include <stdexcept>
#include <utility>

#include "core/mission/mission_json.hpp"
#include "ui/document/mission_document.hpp"

namespace vizir::ui {

Autosaver::Autosaver(MissionDocument* doc, QString recoveryDir, QObject* parent)
    : QObject(parent), doc_(doc), dir_(recoveryDir.isEmpty() ? defaultRecoveryDir()
                                                             : std::move(recoveryDir)) {
  timer_.setInterval(kDefaultIntervalMs);
  connect(&timer_, &QTimer::timeout, this, &Autosaver::autosaveNow);
  timer_.start();
}

QString Autosaver::defaultRecoveryDir() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
         QStringLiteral("/recovery");
}

QString Autosaver::recoveryPathFor(const QString& recoveryDir, const QString& documentPath) {
  const QString name =
      documentPath.isEmpty() ? QStringLiteral("untitled") : QFileInfo(documentPath).completeBaseName();
  return QDir(recoveryDir).filePath(name + QStringLiteral(".autosave.json"));
}

std::optional<QString> Autosaver::findNewerRecovery(const QString& recoveryDir,
                                                    const QString& documentPath) {
  const QFileInfo rec(recoveryPathFor(recoveryDir, documentPath));
  if (!rec.isFile()) return std::nullopt;
  const QFileInfo doc(documentPath);
  if (documentPath.isEmpty() || !doc.exists() || rec.lastModified() > doc.lastModified())
    return rec.absoluteFilePath();
  return std::nullopt;
}

QString Autosaver::currentRecoveryPath() const { return recoveryPathFor(dir_, doc_->path()); }

bool Autosaver::autosaveNow() {
  if (!doc_->isModified()) return false;
  const QString target = currentRecoveryPath();
  try {
    if (!QDir().mkpath(dir_))
      throw std::runtime_error("cannot create " + dir_.toStdString());
    saveMission(doc_->mission(), target.toStdString());
  } catch (const std::exception& e) {
    emit autosaveFailed(QString::fromStdString(e.what()));
    return false;
  }
  if (!lastWritten_.isEmpty() && lastWritten_ != target) QFile::remove(lastWritten_);
  lastWritten_ = target;
  emit autosaved(target);
  return true;
}

void Autosaver::removeRecovery() {
  QFile::remove(currentRecoveryPath());
  if (!lastWritten_.isEmpty()) QFile::remove(lastWritten_);
  lastWritten_.clear();
}

}  // namespace vizir::ui
