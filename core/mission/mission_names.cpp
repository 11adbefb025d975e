#include "core/mission/mission_names.hpp"

namespace vizir {

const char* toString(EllipsoidKind k) {
  switch (k) {
    case EllipsoidKind::Wgs84: return "wgs84";
    case EllipsoidKind::Krasovsky: return "krasovsky";
  }
  return "?";
}

const char* toString(OrbitKind k) {
  switch (k) {
    case OrbitKind::Circular: return "circular";
    case OrbitKind::Keplerian: return "keplerian";
    case OrbitKind::SunSynchronous: return "sun_synchronous";
    case OrbitKind::Tle: return "tle";
    case OrbitKind::Ephemeris: return "ephemeris";
  }
  return "?";
}

const char* toString(RouteKind k) {
  switch (k) {
    case RouteKind::Track: return "track";
    case RouteKind::Orthodromic: return "orthodromic";
    case RouteKind::Curve: return "curve";
    case RouteKind::Area: return "area";
    case RouteKind::Stereo: return "stereo";
  }
  return "?";
}

const char* toString(LawKind k) {
  switch (k) {
    case LawKind::ZeroPitch: return "zero_pitch";
    case LawKind::Alignment: return "alignment";
    case LawKind::Optimal: return "optimal";
    case LawKind::RouteFollowing: return "route_following";
  }
  return "?";
}

const char* toString(ViewKind k) {
  switch (k) {
    case ViewKind::Orbit: return "orbit";
    case ViewKind::Chase: return "chase";
    case ViewKind::Sensor: return "sensor";
    case ViewKind::Free: return "free";
  }
  return "?";
}

std::optional<EllipsoidKind> ellipsoidFromString(const std::string& s) {
  for (auto k : {EllipsoidKind::Wgs84, EllipsoidKind::Krasovsky})
    if (s == toString(k)) return k;
  return std::nullopt;
}

std::optional<OrbitKind> orbitKindFromString(const std::string& s) {
  for (auto k : {OrbitKind::Circular, OrbitKind::Keplerian, OrbitKind::SunSynchronous,
                 OrbitKind::Tle, OrbitKind::Ephemeris})
    if (s == toString(k)) return k;
  return std::nullopt;
}

std::optional<RouteKind> routeKindFromString(const std::string& s) {
  for (auto k : {RouteKind::Track, RouteKind::Orthodromic, RouteKind::Curve, RouteKind::Area,
                 RouteKind::Stereo})
    if (s == toString(k)) return k;
  return std::nullopt;
}

std::optional<LawKind> lawFromString(const std::string& s) {
  for (auto k : {LawKind::ZeroPitch, LawKind::Alignment, LawKind::Optimal, LawKind::RouteFollowing})
    if (s == toString(k)) return k;
  return std::nullopt;
}

std::optional<ViewKind> viewKindFromString(const std::string& s) {
  for (auto k : {ViewKind::Orbit, ViewKind::Chase, ViewKind::Sensor, ViewKind::Free})
    if (s == toString(k)) return k;
  return std::nullopt;
}

LawKind defaultLaw(RouteKind k) {
  return k == RouteKind::Track ? LawKind::Alignment : LawKind::RouteFollowing;
}

bool lawAllowed(RouteKind k, LawKind law) {
  if (k == RouteKind::Track)
    return law == LawKind::ZeroPitch || law == LawKind::Alignment || law == LawKind::Optimal;
  return law == LawKind::RouteFollowing || law == LawKind::Optimal;
}

std::string allowedLawsText(RouteKind k) {
  return k == RouteKind::Track ? "zero_pitch, alignment or optimal" : "route_following or optimal";
}

}  // namespace vizir
