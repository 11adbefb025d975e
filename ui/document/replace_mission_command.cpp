#include "ui/document/replace_mission_command.hpp"

#include <utility>

#include "ui/document/mission_document.hpp"

namespace vizir::ui {

ReplaceMissionCommand::ReplaceMissionCommand(MissionDocument* doc, Mission after,
                                             const QString& text, QUndoCommand* parent)
    : QUndoCommand(text, parent), doc_(doc), before_(doc->mission()), after_(std::move(after)) {}

void ReplaceMissionCommand::undo() { doc_->setMissionData(before_); }

void ReplaceMissionCommand::redo() { doc_->setMissionData(after_); }

}  // namespace vizir::ui
