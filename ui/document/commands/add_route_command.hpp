// Adds a route at the end of the list: routes may be in any order (doc/formats.md §2.9),
// the index is the file's and stays; the computation and the timeline follow start times.
// Undo removes it.
#pragma once

#include "core/mission/mission_names.hpp"
#include "ui/document/replace_mission_command.hpp"

namespace vizir::ui {

class AddRouteCommand : public ReplaceMissionCommand {
 public:
  AddRouteCommand(MissionDocument* doc, const RouteSpec& route);
  /// Where the route goes in doc's routes (the end).
  int index() const { return index_; }

 private:
  static Mission edited(const Mission& m, const RouteSpec& route);
  int index_;
};

}  // namespace vizir::ui
