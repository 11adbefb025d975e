// Moves one point of a route (the end of a drag on the map).
#pragma once

#include "ui/document/replace_mission_command.hpp"

namespace vizir::ui {

class MoveRoutePointCommand : public ReplaceMissionCommand {
 public:
  MoveRoutePointCommand(MissionDocument* doc, int route, int index, const LatLonDeg& to);

 private:
  static Mission edited(const Mission& m, int route, int index, const LatLonDeg& to);
};

}  // namespace vizir::ui
