// Every question and report the main window puts to the user, behind one interface so tests
// (and the --screenshot mode) can answer without modal dialogs. DialogPrompts is the real one.
#pragma once

#include <QDateTime>
#include <QString>
#include <QStringList>

class QWidget;

namespace vizir::ui {

class UserPrompts {
 public:
  enum class SaveChoice { Save, Discard, Cancel };

  virtual ~UserPrompts() = default;
  /// A failed action: `summary` says what ("Cannot open demo.json"), `lines` every problem,
  /// each a full "file: /json/path: message" line for a scenario.
  virtual void reportErrors(QWidget* parent, const QString& summary, const QStringList& lines) = 0;
  /// Something the user should know that is not an error of theirs.
  virtual void inform(QWidget* parent, const QString& summary, const QString& text) = 0;
  /// An autosaved copy newer than the file exists: load it instead?
  virtual bool offerRecovery(QWidget* parent, const QString& documentName,
                             const QString& recoveryPath, const QDateTime& savedAt) = 0;
  /// The document has unsaved changes and is about to be closed or replaced.
  virtual SaveChoice askSaveChanges(QWidget* parent, const QString& documentName) = 0;
};

}  // namespace vizir::ui
