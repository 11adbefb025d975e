// Building blocks of the path-following route kinds (orthodromic with legs, curve, area, stereo):
// one route-following segment along a RouteCurve (000 §2), slews between segments
// (core/guidance/slew.hpp), and chains of segments spaced in time so that each slew fits.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "core/guidance/guidance_plan.hpp"
#include "core/guidance/slew.hpp"

namespace vizir {

struct SegmentContext {
  const Mission& mission;
  const GuidanceEnvironment& env;
  double node_step_s;
  SlewLimits limits;
};

/// Route following along `curve` from t0 for at most max_duration_s; the entry's route_index is
/// `route_index`. NoSolutionError where the curve cannot be followed.
RouteGuidance buildPathSegment(const SegmentContext& ctx, int route_index,
                               std::shared_ptr<const RouteCurve> curve, double t0_s,
                               double max_duration_s);

/// The slew entry (route_index -1) from the end of `a` to the start of `b`; InputError naming the
/// missing time when the gap is too short.
RouteGuidance buildSlew(const SegmentContext& ctx, const RouteGuidance& a, const RouteGuidance& b);

/// A way of building the next segment of a chain given its start time.
using SegmentFactory = std::function<RouteGuidance(double t0_s)>;

/// Appends to `out` (which ends with a segment) a slew and the segment `next` started as early
/// as the slew allows (from the end of the last segment, in a few iterations on the slew's
/// minimum duration). Returns false, leaving `out` unchanged, if `next` throws NoSolutionError
/// at every start tried.
bool appendAfterSlew(const SegmentContext& ctx, std::vector<RouteGuidance>& out,
                     const SegmentFactory& next);

/// Orthodromic route through three points or more: consecutive geodesic legs joined by slews.
/// Curve route: one segment along the spline through the points, its curvature checked first
/// against 000 eq 12. Area and stereo: see area_strips.hpp, stereo_pair.hpp.
std::vector<RouteGuidance> buildLegs(const SegmentContext& ctx, int route_index);
std::vector<RouteGuidance> buildCurve(const SegmentContext& ctx, int route_index);

/// Whether the route is built here (else by guidance_plan.cpp's buildRoute).
bool isSegmentedRoute(const RouteSpec& spec);
std::vector<RouteGuidance> buildSegmentedRoute(const SegmentContext& ctx, int route_index);
/// All routes' entries (one list per route, each in time order) flattened in time order (of
/// their starts, whatever the file's order) with a slew between consecutive routes. When two
/// routes overlap in time or a gap is too short for its slew (with the missing time): InputError
/// naming both routes by `label`, or with `failures`, the later route is left out and recorded
/// there and the next one is joined to the last kept.
std::vector<RouteGuidance> joinRoutesWithSlews(const SegmentContext& ctx,
                                               std::vector<std::vector<RouteGuidance>> routes,
                                               const std::function<std::string(int)>& label,
                                               std::vector<RouteFailure>* failures = nullptr);

/// Latest time such a route may need the environment for.
double segmentedRouteEndBound_s(const RouteSpec& spec, double path_bound_s);

}  // namespace vizir
