// Deletes one point of a route (Delete key or the map's context menu).
#pragma once

#include "ui/document/replace_mission_command.hpp"

namespace vizir::ui {

class RemoveRoutePointCommand : public ReplaceMissionCommand {
 public:
  RemoveRoutePointCommand(MissionDocument* doc, int route, int index);

 private:
  static Mission edited(const Mission& m, int route, int index);
};

}  // namespace vizir::ui
