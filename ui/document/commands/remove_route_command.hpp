// Deletes route `route`. Undo puts it back at its index.
#pragma once

#include "ui/document/replace_mission_command.hpp"

namespace vizir::ui {

class RemoveRouteCommand : public ReplaceMissionCommand {
 public:
  RemoveRouteCommand(MissionDocument* doc, int route);

 private:
  static Mission edited(const Mission& m, int route);
};

}  // namespace vizir::ui
