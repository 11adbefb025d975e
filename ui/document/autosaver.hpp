// Crash insurance: every interval (30 s) a modified document is written, atomically through
// saveMission, to <recovery dir>/<name>.autosave.json, where the recovery dir defaults to
// QStandardPaths::AppDataLocation/recovery. A clean exit, a save or a discard removes it; a
// recovery file left newer than its document means the last session did not end cleanly.
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <optional>

namespace vizir::ui {

class MissionDocument;

class Autosaver : public QObject {
  Q_OBJECT

 public:
  static constexpr int kDefaultIntervalMs = 30000;

  /// `recoveryDir` empty: defaultRecoveryDir(). The timer starts at once.
  Autosaver(MissionDocument* doc, QString recoveryDir = QString(), QObject* parent = nullptr);

  static QString defaultRecoveryDir();
  /// <recoveryDir>/<name>.autosave.json, name the document file's base name or "untitled".
  static QString recoveryPathFor(const QString& recoveryDir, const QString& documentPath);
  /// The recovery file of `documentPath` if it exists and is newer than the document (or the
  /// document does not exist). The startup check; no dialog involved.
  static std::optional<QString> findNewerRecovery(const QString& recoveryDir,
                                                  const QString& documentPath);

  const QString& recoveryDir() const { return dir_; }
  QString currentRecoveryPath() const;
  void setInterval(int ms) { timer_.setInterval(ms); }
  int interval() const { return timer_.interval(); }

  /// Writes the recovery file now if the document is modified. True when written.
  bool autosaveNow();
  /// Removes the recovery file of the current document (and one written under an older name).
  void removeRecovery();

 signals:
  void autosaved(const QString& recoveryPath);
  void autosaveFailed(const QString& message);

 private:
  MissionDocument* doc_;
  QString dir_;
  QString lastWritten_;
  QTimer timer_;
};

}  // namespace vizir::ui
