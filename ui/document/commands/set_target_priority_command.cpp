#include "ui/document/commands/set_target_priority_command.hpp"

#include <QCoreApplication>

#include "ui/document/mission_document.hpp"

namespace vizir::ui {

SetTargetPriorityCommand::SetTargetPriorityCommand(MissionDocument* doc, int target, int priority)
    : ReplaceMissionCommand(doc, edited(doc->mission(), target, priority),
                            QCoreApplication::translate("commands", "Set the priority of %1 to %2")
                                .arg(QString::fromStdString(doc->mission().targets.at(target).name))
                                .arg(priority)) {}

Mission SetTargetPriorityCommand::edited(const Mission& m, int target, int priority) {
  Mission out = m;
  out.targets.at(target).priority = priority;
  return out;
}

}  // namespace vizir::ui
