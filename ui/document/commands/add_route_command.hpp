// Adds a route at its place in start_s order (the scenario's routes are sorted by start time),
// after any route starting at the same time. Undo removes it.
#pragma once

#include "core/mission/mission_names.hpp"
#include "ui/document/replace_mission_command.hpp"

namespace vizir::ui {

class AddRouteCommand : public ReplaceMissionCommand {
 public:
  AddRouteCommand(MissionDocument* doc, const RouteSpec& route);
  /// Where the route goes in doc's routes.
  int index() const { return index_; }
  static int insertionIndex(const Mission& m, double start_s);

 private:
  static Mission edited(const Mission& m, const RouteSpec& route);
  int index_;
};

}  // namespace vizir::ui
