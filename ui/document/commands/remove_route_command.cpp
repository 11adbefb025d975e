#include "ui/document/commands/remove_route_command.hpp"

#include <QCoreApplication>

#include "ui/document/mission_document.hpp"

namespace vizir::ui {

RemoveRouteCommand::RemoveRouteCommand(MissionDocument* doc, int route)
    : ReplaceMissionCommand(doc, edited(doc->mission(), route),
                            QCoreApplication::translate("commands", "Delete route %1").arg(route)) {}

Mission RemoveRouteCommand::edited(const Mission& m, int route) {
  Mission out = m;
  out.routes.erase(out.routes.begin() + route);
  return out;
}

}  // namespace vizir::ui
