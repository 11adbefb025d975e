#include "ui/document/commands/move_route_point_command.hpp"

#include <QCoreApplication>

#include "ui/document/mission_document.hpp"
#include "ui/document/route_points.hpp"

namespace vizir::ui {

MoveRoutePointCommand::MoveRoutePointCommand(MissionDocument* doc, int route, int index,
                                             const LatLonDeg& to)
    : ReplaceMissionCommand(doc, edited(doc->mission(), route, index, to),
                            QCoreApplication::translate("commands", "Move point %1 of route %2")
                                .arg(index)
                                .arg(route)) {}

Mission MoveRoutePointCommand::edited(const Mission& m, int route, int index, const LatLonDeg& to) {
  Mission out = m;
  RouteSpec& r = out.routes.at(route);
  std::vector<LatLonDeg> pts = routePoints(r);
  pts.at(index) = to;
  setRoutePoints(r, pts);
  return out;
}

}  // namespace vizir::ui
