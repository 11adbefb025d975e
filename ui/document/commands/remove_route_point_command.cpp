#include "ui/document/commands/remove_route_point_command.hpp"

#include <QCoreApplication>

#include "ui/document/mission_document.hpp"
#include "ui/document/route_points.hpp"

namespace vizir::ui {

RemoveRoutePointCommand::RemoveRoutePointCommand(MissionDocument* doc, int route, int index)
    : ReplaceMissionCommand(doc, edited(doc->mission(), route, index),
                            QCoreApplication::translate("commands", "Delete point %1 of route %2")
                                .arg(index)
                                .arg(route)) {}

Mission RemoveRoutePointCommand::edited(const Mission& m, int route, int index) {
  Mission out = m;
  RouteSpec& r = out.routes.at(route);
  std::vector<LatLonDeg> pts = routePoints(r);
  pts.erase(pts.begin() + index);
  setRoutePoints(r, pts);
  return out;
}

}  // namespace vizir::ui
