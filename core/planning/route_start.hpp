// Where a route drawn on the map starts: in the visibility window
// (route_visibility.hpp: every point above its horizon and within spacecraft.max_off_nadir_deg)
// nearest to the pass where it was drawn, i.e. to the time t_best when the route is seen most
// nearly from above (the smallest worst off-nadir angle of its points), among the windows in
// which the whole route fits. The route's imaging time is estimated: a track route's duration_s
// [60 s]; a path route (orthodromic, curve) its length over the ground speed of the boresight,
// V* rho / f (000 §2: the image moves at V* on the detector; rho the range at t_best), at most its
// duration_s; area and stereo routes search their own window from start_s, so they start at the
// window's beginning. The start is t_best minus half the imaging time, clamped so that
// [start, start + duration] lies in the window.
#pragma once

#include <optional>
#include <vector>

#include "core/guidance/guidance_environment.hpp"
#include "core/mission/mission.hpp"
#include "core/planning/route_visibility.hpp"

namespace vizir {

struct RouteStart {
  double start_s = 0.0;
  double t_best_s = 0.0;      ///< smallest worst off-nadir angle of the points, in the window
  double duration_s = 0.0;    ///< the imaging time estimated
  TimeWindow window;          ///< the visibility window chosen
};

/// A path route's imaging time seen from the spacecraft at t: the length of the polyline over the
/// boresight's ground speed V* rho / f (000 §2: the image moves at V* on the detector), rho the
/// range at t to its middle point.
double pathImagingTime_s(const Mission& mission, const GuidanceEnvironment& env,
                         const std::vector<LatLonDeg>& points, double height_m, double t_s);

/// Best start of `spec` with the given points (the document's, or the ones being drawn) over
/// [t0_s, t1_s] of env; nullopt without points or when no window holds the route.
std::optional<RouteStart> bestRouteStart(const Mission& mission, const RouteSpec& spec,
                                         const std::vector<LatLonDeg>& points,
                                         const GuidanceEnvironment& env, double t0_s, double t1_s);

}  // namespace vizir
