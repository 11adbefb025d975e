#include "ui/util/mission_names.hpp"

#include "core/mission/mission_names.hpp"

namespace vizir::ui {

QString ellipsoidName(EllipsoidKind k) {
  switch (k) {
    case EllipsoidKind::Wgs84: return QStringLiteral("wgs84");
    case EllipsoidKind::Krasovsky: return QStringLiteral("krasovsky");
  }
  return QStringLiteral("?");
}

QString orbitKindName(OrbitKind k) { return QString::fromLatin1(toString(k)); }

QString routeKindName(RouteKind k) {
  switch (k) {
    case RouteKind::Track: return QStringLiteral("track");
    case RouteKind::Orthodromic: return QStringLiteral("orthodromic");
    case RouteKind::Curve: return QStringLiteral("curve");
    case RouteKind::Area: return QStringLiteral("area");
    case RouteKind::Stereo: return QStringLiteral("stereo");
  }
  return QStringLiteral("?");
}

QString lawName(LawKind k) {
  switch (k) {
    case LawKind::ZeroPitch: return QStringLiteral("zero_pitch");
    case LawKind::Alignment: return QStringLiteral("alignment");
    case LawKind::Optimal: return QStringLiteral("optimal");
    case LawKind::RouteFollowing: return QStringLiteral("route_following");
  }
  return QStringLiteral("?");
}

}  // namespace vizir::ui
