// Replaces one route's settings (the route panel: start, duration, law, reference array, pointing).
#pragma once

#include "ui/document/replace_mission_command.hpp"

namespace vizir::ui {

class EditRouteCommand : public ReplaceMissionCommand {
 public:
  EditRouteCommand(MissionDocument* doc, int route, const RouteSpec& after);

 private:
  static Mission edited(const Mission& m, int route, const RouteSpec& after);
};

}  // namespace vizir::ui
