// The scenario file's names of the Mission enums ("sun_synchronous", "route_following"), for
// display. Labels only: the JSON reader/writer in core stays the authority on the file format.
#pragma once

#include <QString>

#include "core/mission/mission.hpp"

namespace vizir::ui {

QString ellipsoidName(EllipsoidKind k);
QString orbitKindName(OrbitKind k);
QString routeKindName(RouteKind k);
QString lawName(LawKind k);

}  // namespace vizir::ui
