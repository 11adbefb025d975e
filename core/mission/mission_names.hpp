// The scenario file's names of the Mission enums ("circular", "route_following", ...) and the
// route-kind/law pairing rules of doc/formats.md §2.9 (two families of route).
#pragma once

#include <optional>
#include <string>

#include "core/mission/mission.hpp"

namespace vizir {

const char* toString(EllipsoidKind k);
const char* toString(OrbitKind k);
const char* toString(RouteKind k);
const char* toString(LawKind k);
const char* toString(ViewKind k);

std::optional<EllipsoidKind> ellipsoidFromString(const std::string& s);
std::optional<OrbitKind> orbitKindFromString(const std::string& s);
std::optional<RouteKind> routeKindFromString(const std::string& s);
std::optional<LawKind> lawFromString(const std::string& s);
std::optional<ViewKind> viewKindFromString(const std::string& s);

/// Track routes default to alignment, path-following routes to route_following.
LawKind defaultLaw(RouteKind k);
/// Track: zero_pitch, alignment, optimal. Orthodromic, curve, area, stereo: route_following,
/// optimal.
bool lawAllowed(RouteKind k, LawKind law);
/// "zero_pitch, alignment or optimal": the laws a route kind takes, for messages.
std::string allowedLawsText(RouteKind k);

}  // namespace vizir
