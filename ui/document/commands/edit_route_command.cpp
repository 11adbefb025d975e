#include "ui/document/commands/edit_route_command.hpp"

#include <QCoreApplication>

#include "ui/document/mission_document.hpp"

namespace vizir::ui {

EditRouteCommand::EditRouteCommand(MissionDocument* doc, int route, const RouteSpec& after)
    : ReplaceMissionCommand(doc, edited(doc->mission(), route, after),
                            QCoreApplication::translate("commands", "Edit route %1").arg(route)) {}

Mission EditRouteCommand::edited(const Mission& m, int route, const RouteSpec& after) {
  Mission out = m;
  out.routes.at(route) = after;
  return out;
}

}  // namespace vizir::ui
