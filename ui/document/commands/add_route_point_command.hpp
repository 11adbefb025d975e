// Appends a point to a route (a click on the map while drawing); a stereo route's target moves there.
#pragma once

#include "ui/document/replace_mission_command.hpp"

namespace vizir::ui {

class AddRoutePointCommand : public ReplaceMissionCommand {
 public:
  AddRoutePointCommand(MissionDocument* doc, int route, const LatLonDeg& point);

 private:
  static Mission edited(const Mission& m, int route, const LatLonDeg& point);
};

}  // namespace vizir::ui
