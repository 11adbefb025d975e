// The scenario file's names of the Mission enums ("sun_synchronous", "route_following") as
// QStrings, for display: core/mission/mission_names (the file format's one table) converted.
#pragma once

#include <QString>

#include "core/mission/mission.hpp"

namespace vizir::ui {

QString ellipsoidName(EllipsoidKind k);
QString orbitKindName(OrbitKind k);
QString routeKindName(RouteKind k);
QString lawName(LawKind k);

}  // namespace vizir::ui
