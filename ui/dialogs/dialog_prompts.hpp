// UserPrompts through message boxes: errors list every line (the first ones in the box, all of
// them in the details), questions use the platform's standard buttons.
#pragma once

#include "ui/dialogs/user_prompts.hpp"

namespace vizir::ui {

class DialogPrompts : public UserPrompts {
 public:
  void reportErrors(QWidget* parent, const QString& summary, const QStringList& lines) override;
  void inform(QWidget* parent, const QString& summary, const QString& text) override;
  bool offerRecovery(QWidget* parent, const QString& documentName, const QString& recoveryPath,
                     const QDateTime& savedAt) override;
  SaveChoice askSaveChanges(QWidget* parent, const QString& documentName) override;
};

}  // namespace vizir::ui
