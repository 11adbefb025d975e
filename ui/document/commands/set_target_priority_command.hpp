// Sets one target's priority (the Targets dock's list; the planner takes larger first). Undo
// restores it.
#pragma once

#include "ui/document/replace_mission_command.hpp"

namespace vizir::ui {

class SetTargetPriorityCommand : public ReplaceMissionCommand {
 public:
  SetTargetPriorityCommand(MissionDocument* doc, int target, int priority);

 private:
  static Mission edited(const Mission& m, int target, int priority);
};

}  // namespace vizir::ui
