// Missions for the route tests: the demo mission's spacecraft and camera with routes placed
// relative to its ground track (so they are reachable whatever the orbit's details).
#pragma once

#include <GeographicLib/Geodesic.hpp>

#include "core/earth/constants.hpp"
#include "core/guidance/guidance_environment.hpp"
#include "core/mission/mission_json.hpp"

namespace vizir::test {

inline Mission demoMission() { return loadMission(VIZIR_SOURCE_DIR "/resources/missions/demo.json"); }

/// The point `across_m` to the right of the sub-satellite point at t and `along_m` ahead of it
/// (geodesic offsets along the ground track's azimuth there).
inline LatLonDeg besideTrack(const Mission& m, double t_s, double across_m, double along_m = 0.0) {
  const GuidanceEnvironment env(m, t_s - 5.0, t_s + 5.0);
  const Ellipsoid& e = env.ellipsoid();
  const Geodetic a = e.toGeodetic(env.at(t_s).ecef.r_m);
  const Geodetic b = e.toGeodetic(env.at(t_s + 1.0).ecef.r_m);
  const GeographicLib::Geodesic g(e.a_m(), e.f());
  double s12 = 0, azi1 = 0, azi2 = 0;
  g.Inverse(a.lat_rad * kRadToDeg, a.lon_rad * kRadToDeg, b.lat_rad * kRadToDeg,
            b.lon_rad * kRadToDeg, s12, azi1, azi2);
  double lat = 0, lon = 0, lat2 = 0, lon2 = 0;
  g.Direct(a.lat_rad * kRadToDeg, a.lon_rad * kRadToDeg, azi1, along_m, lat, lon);
  g.Direct(lat, lon, azi1 + 90.0, across_m, lat2, lon2);
  return {lat2, lon2};
}

inline RouteSpec pathRoute(RouteKind kind, double start_s, std::vector<LatLonDeg> points) {
  RouteSpec r;
  r.kind = kind;
  r.law = LawKind::RouteFollowing;
  r.start_s = start_s;
  r.points_deg = std::move(points);
  return r;
}

}  // namespace vizir::test
