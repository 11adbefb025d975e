// The route the plan flies to image a target in one of its windows, and what that
// route's guidance predicts there.
//  - A point target: an orthodromic route of imaging.strip_length_km centred on the point, along
//    the image's direction (the ground track's: the spacecraft's velocity relative to the Earth
//    projected on the target's tangent plane, so the image runs along the flight as the detector
//    columns want it), its middle at the window's middle (its start clamped so that it lies in
//    the window: nullopt when it is longer than the window).
//  - An area target: an area route over its polygon (strips, core/guidance/area_strips.hpp)
//    started at the window's start; the guidance decides how long its strips take.
// Quality: the route's guidance alone (computeMissionPlan without the closed loop: the
// actuators' check included), sampled at the middle of each imaging stretch; the smear is
// guidance.csv's smear_max_px there (core/imaging/image_quality.hpp's one definition). The law
// is route_following, or optimal when it predicts less smear where route_following's is over
// the 0.5 px requirement (002 §1.2).
#pragma once

#include <optional>
#include <string>

#include "core/guidance/guidance_environment.hpp"
#include "core/mission/mission.hpp"
#include "core/opportunity/window_search.hpp"

namespace vizir {

enum class OpportunityVerdict { Ok, SmearOver, TooCurved, NoAnswer };

/// "ok", "smear over 0.5 px", "too curved", "no answer".
const char* toString(OpportunityVerdict v);

/// The route for `target` in `window` (named after the target), or nullopt with `why`.
std::optional<RouteSpec> targetRoute(const Mission& mission, const GuidanceEnvironment& env,
                                     const TargetSpec& target, const ImagingWindow& window,
                                     std::string& why);

struct RouteQuality {
  LawKind law = LawKind::RouteFollowing;
  std::optional<double> smear_px;  ///< the worst over the route's stretches' middles
  OpportunityVerdict verdict = OpportunityVerdict::NoAnswer;
  std::string note;                ///< why there is no answer, or the curvature warning
  double t0_s = 0.0, t1_s = 0.0;   ///< the route's computed span
};

/// The route's guidance alone with `route.law` (the mission's other routes left out).
RouteQuality routeQuality(const Mission& mission, const RouteSpec& route);

/// routeQuality with route_following, and with optimal when that is over the requirement (the
/// better one is kept, its law set in `route`).
RouteQuality bestRouteQuality(const Mission& mission, RouteSpec& route);

}  // namespace vizir
