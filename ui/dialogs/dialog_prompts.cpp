#include "ui/dialogs/dialog_prompts.hpp"

#include <QCoreApplication>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>

namespace vizir::ui {

namespace {
constexpr int kLinesShown = 8;
QString tr(const char* s) { return QCoreApplication::translate("DialogPrompts", s); }
}  // namespace

void DialogPrompts::reportErrors(QWidget* parent, const QString& summary,
                                 const QStringList& lines) {
  QMessageBox box(QMessageBox::Warning, tr("Vizir"), summary, QMessageBox::Ok, parent);
  QStringList shown = lines.mid(0, kLinesShown);
  if (lines.size() > kLinesShown)
    shown << tr("… and %1 more (see Show Details)").arg(lines.size() - kLinesShown);
  box.setInformativeText(shown.join(QChar('\n')));
  if (lines.size() > 1) box.setDetailedText(lines.join(QChar('\n')));
  box.setTextInteractionFlags(Qt::TextSelectableByMouse);
  box.exec();
}

void DialogPrompts::inform(QWidget* parent, const QString& summary, const QString& text) {
  QMessageBox box(QMessageBox::Information, tr("Vizir"), summary, QMessageBox::Ok, parent);
  box.setInformativeText(text);
  box.exec();
}

bool DialogPrompts::offerRecovery(QWidget* parent, const QString& documentName,
                                  const QString& recoveryPath, const QDateTime& savedAt) {
  QMessageBox box(QMessageBox::Question, tr("Vizir"),
                  tr("An autosaved copy of “%1” newer than the file was found.").arg(documentName),
                  QMessageBox::NoButton, parent);
  box.setInformativeText(tr("It was saved %1, probably by a session that did not end "
                            "normally.\n\n%2\n\nRecover it? Its changes will be unsaved until "
                            "you save.")
                             .arg(QLocale().toString(savedAt, QLocale::ShortFormat), recoveryPath));
  QPushButton* recover = box.addButton(tr("Recover"), QMessageBox::AcceptRole);
  box.addButton(tr("Open the File"), QMessageBox::RejectRole);
  box.setDefaultButton(recover);
  box.exec();
  return box.clickedButton() == static_cast<QAbstractButton*>(recover);
}

UserPrompts::SaveChoice DialogPrompts::askSaveChanges(QWidget* parent, const QString& documentName) {
  const auto b = QMessageBox::warning(
      parent, tr("Vizir"), tr("Save the changes to “%1”?").arg(documentName),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (b == QMessageBox::Save) return SaveChoice::Save;
  if (b == QMessageBox::Discard) return SaveChoice::Discard;
  return SaveChoice::Cancel;
}

}  // namespace vizir::ui
