#include "ui/document/commands/set_view_command.hpp"

#include <QCoreApplication>

#include "core/mission/mission_names.hpp"
#include "ui/document/mission_document.hpp"

namespace vizir::ui {

SetViewCommand::SetViewCommand(MissionDocument* doc, const ViewSpec& after, quint64 gesture)
    : QUndoCommand(QCoreApplication::translate("commands", "Change the %1 view")
                       .arg(QString::fromLatin1(toString(after.kind)))),
      doc_(doc),
      before_(doc->mission().view),
      after_(after),
      gesture_(gesture) {}

void SetViewCommand::undo() { doc_->setViewData(before_); }

void SetViewCommand::redo() { doc_->setViewData(after_); }

bool SetViewCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = dynamic_cast<const SetViewCommand*>(other);
  if (!o || o->doc_ != doc_ || o->gesture_ != gesture_) return false;
  after_ = o->after_;
  setText(o->text());
  setObsolete(before_ && *before_ == after_);  // a gesture that ends where it began
  return true;
}

}  // namespace vizir::ui
