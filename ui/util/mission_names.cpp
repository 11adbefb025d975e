#include "ui/util/mission_names.hpp"

#include "core/mission/mission_names.hpp"

namespace vizir::ui {

QString ellipsoidName(EllipsoidKind k) { return QString::fromLatin1(toString(k)); }
QString orbitKindName(OrbitKind k) { return QString::fromLatin1(toString(k)); }
QString routeKindName(RouteKind k) { return QString::fromLatin1(toString(k)); }
QString lawName(LawKind k) { return QString::fromLatin1(toString(k)); }

}  // namespace vizir::ui
