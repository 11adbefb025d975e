// Appends a point to a route (a click on the map while drawing); a stereo route's target moves there.
#pragma once

#include <optional>

#include "ui/document/replace_mission_command.hpp"

namespace vizir::ui {

class AddRoutePointCommand : public ReplaceMissionCommand {
 public:
  /// With start_s, the route's start moves there in the same step (a drawn route's start follows
  /// its points, core/planning/route_start.hpp).
  AddRoutePointCommand(MissionDocument* doc, int route, const LatLonDeg& point,
                       std::optional<double> start_s = std::nullopt);

 private:
  static Mission edited(const Mission& m, int route, const LatLonDeg& point, std::optional<double> start_s);
};

}  // namespace vizir::ui
