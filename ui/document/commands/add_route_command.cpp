#include "ui/document/commands/add_route_command.hpp"

#include <QCoreApplication>

#include "ui/document/mission_document.hpp"

namespace vizir::ui {

AddRouteCommand::AddRouteCommand(MissionDocument* doc, const RouteSpec& route)
    : ReplaceMissionCommand(doc, edited(doc->mission(), route),
                            QCoreApplication::translate("commands", "Add %1 route")
                                .arg(QString::fromLatin1(toString(route.kind)))),
      index_(insertionIndex(doc->mission(), route.start_s)) {}

int AddRouteCommand::insertionIndex(const Mission& m, double start_s) {
  int i = static_cast<int>(m.routes.size());
  while (i > 0 && m.routes[i - 1].start_s > start_s) --i;
  return i;
}

Mission AddRouteCommand::edited(const Mission& m, const RouteSpec& route) {
  Mission out = m;
  out.routes.insert(out.routes.begin() + insertionIndex(m, route.start_s), route);
  return out;
}

}  // namespace vizir::ui
