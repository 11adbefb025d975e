#include "ui/document/commands/add_route_command.hpp"

#include <QCoreApplication>

#include "ui/document/mission_document.hpp"

namespace vizir::ui {

AddRouteCommand::AddRouteCommand(MissionDocument* doc, const RouteSpec& route)
    : ReplaceMissionCommand(doc, edited(doc->mission(), route),
                            QCoreApplication::translate("commands", "Add %1 route")
                                .arg(QString::fromLatin1(toString(route.kind)))),
      index_(static_cast<int>(doc->mission().routes.size())) {}

Mission AddRouteCommand::edited(const Mission& m, const RouteSpec& route) {
  Mission out = m;
  out.routes.push_back(route);
  return out;
}

}  // namespace vizir::ui
