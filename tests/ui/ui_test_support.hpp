// Shared by the GUI tests: isolated settings, prompts that record instead of showing dialogs,
// and mission files to open.
#pragma once

#include <QString>
#include <QStringList>
#include <QTemporaryDir>

#include "core/mission/mission.hpp"
#include "ui/dialogs/user_prompts.hpp"
#include "ui/worker/guidance_worker.hpp"

namespace vizir::ui::test {

/// Call first in initTestCase: QStandardPaths test mode, a test organisation, and QSettings
/// files inside `dir`, so no test reads or writes the user's real settings.
void isolateSettings(const QTemporaryDir& dir);

/// A mission with one route of each family, the values of doc/formats.md §2's example.
Mission sampleMission();
/// Writes missionToJson(m) to `path`.
void writeMission(const Mission& m, const QString& path);
/// resources/missions/demo.json if the repository has it, else empty.
QString demoMissionPath();
/// The demo mission computed as the window computes it (ui::computeMission).
ComputeResultPtr computeDemo();
QByteArray readAll(const QString& path);
void writeText(const QString& path, const QByteArray& text);

class RecordingPrompts : public UserPrompts {
 public:
  struct Log {
    QStringList errorSummaries;
    QStringList errorLines;
    QStringList infos;
    int recoveryOffers = 0;
    int saveQuestions = 0;
  };
  /// `log` outlives the prompts (the window owns them).
  explicit RecordingPrompts(Log* log) : log_(log) {}
  bool recoverAnswer = true;
  SaveChoice saveAnswer = SaveChoice::Discard;

  void reportErrors(QWidget*, const QString& summary, const QStringList& lines) override {
    log_->errorSummaries << summary;
    log_->errorLines << lines;
  }
  void inform(QWidget*, const QString& summary, const QString& text) override {
    log_->infos << summary + QChar('\n') + text;
  }
  bool offerRecovery(QWidget*, const QString&, const QString&, const QDateTime&) override {
    ++log_->recoveryOffers;
    return recoverAnswer;
  }
  SaveChoice askSaveChanges(QWidget*, const QString&) override {
    ++log_->saveQuestions;
    return saveAnswer;
  }

 private:
  Log* log_;
};

}  // namespace vizir::ui::test
