// The points a route is drawn and edited by, whatever its kind: orthodromic and curve routes
// their polyline (points_deg), area routes their polygon, stereo routes their one target, track
// routes none (they follow the orbit).
#pragma once

#include <vector>

#include "core/mission/mission.hpp"

namespace vizir::ui {

std::vector<LatLonDeg> routePoints(const RouteSpec& r);
/// Replaces the points of `r` (a stereo route keeps the last one given; track: nothing).
void setRoutePoints(RouteSpec& r, const std::vector<LatLonDeg>& points);
/// Whether clicks add points to routes of this kind (stereo holds one: a click moves it).
bool takesPoints(RouteKind k);
/// Fewest points a route of this kind needs (doc/formats.md §2.9): orthodromic 2, curve and area 3.
int minimumPoints(RouteKind k);

}  // namespace vizir::ui
