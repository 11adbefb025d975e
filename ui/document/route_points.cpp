#include "ui/document/route_points.hpp"

namespace vizir::ui {

std::vector<LatLonDeg> routePoints(const RouteSpec& r) {
  switch (r.kind) {
    case RouteKind::Orthodromic:
    case RouteKind::Curve: return r.points_deg;
    case RouteKind::Area: return r.polygon_deg;
    case RouteKind::Stereo: return {r.target_deg};
    case RouteKind::Track: return {};
  }
  return {};
}

void setRoutePoints(RouteSpec& r, const std::vector<LatLonDeg>& points) {
  switch (r.kind) {
    case RouteKind::Orthodromic:
    case RouteKind::Curve: r.points_deg = points; break;
    case RouteKind::Area: r.polygon_deg = points; break;
    case RouteKind::Stereo:
      if (!points.empty()) r.target_deg = points.back();
      break;
    case RouteKind::Track: break;
  }
}

bool takesPoints(RouteKind k) { return k != RouteKind::Track && k != RouteKind::Stereo; }

int minimumPoints(RouteKind k) {
  switch (k) {
    case RouteKind::Orthodromic: return 2;
    case RouteKind::Curve:
    case RouteKind::Area: return 3;
    case RouteKind::Stereo: return 1;
    case RouteKind::Track: return 0;
  }
  return 0;
}

}  // namespace vizir::ui
