#include "ui/document/commands/add_route_point_command.hpp"

#include <QCoreApplication>

#include "ui/document/mission_document.hpp"
#include "ui/document/route_points.hpp"

namespace vizir::ui {

AddRoutePointCommand::AddRoutePointCommand(MissionDocument* doc, int route, const LatLonDeg& point,
                                           std::optional<double> start_s)
    : ReplaceMissionCommand(doc, edited(doc->mission(), route, point, start_s),
                            QCoreApplication::translate("commands", "Add point to route %1").arg(route)) {}

Mission AddRoutePointCommand::edited(const Mission& m, int route, const LatLonDeg& point,
                                     std::optional<double> start_s) {
  Mission out = m;
  RouteSpec& r = out.routes.at(route);
  if (start_s) r.start_s = *start_s;
  std::vector<LatLonDeg> pts = routePoints(r);
  pts.push_back(point);
  setRoutePoints(r, pts);
  return out;
}

}  // namespace vizir::ui
