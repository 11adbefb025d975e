// What the map draws of a computed mission, in geodetic degrees with times: the sub-satellite
// ground track over the span, each route's boresight trace (the plan's target_lat/lon) and the
// ground tracks of each detector array's two ends (the swath edges). Built in the worker with
// the result, so the GUI thread only paints.
#pragma once

#include <vector>

#include "core/guidance/guidance_plan.hpp"

namespace vizir {

struct GeoTimePoint {
  double t_s = 0.0;
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

struct SwathEdges {
  std::vector<GeoTimePoint> left, right;  ///< ground points of the array's ends, same times
};

struct RouteGround {
  std::vector<GeoTimePoint> trace;      ///< boresight target, every trace step
  std::vector<double> off_nadir_deg;    ///< at the trace's times
  std::vector<SwathEdges> arrays;       ///< one per camera array
};

constexpr double kGroundTrackStep_s = 10.0;
constexpr double kTraceStep_s = 1.0;

/// Sub-satellite points (geodetic) at t0, every multiple of the step inside, and t1; [t0, t1]
/// inside the environment's span.
std::vector<GeoTimePoint> groundTrack(const GuidanceEnvironment& env, double t0_s, double t1_s,
                                      double step_s = kGroundTrackStep_s);

/// The trace and swath of one computed route. Rays that miss the Earth leave gaps (skipped).
RouteGround routeGround(const GuidancePlan& plan, const RouteGuidance& route,
                        double step_s = kTraceStep_s);

/// Ground points of each array's left end, centre and right end at one sample (nullopt-free:
/// a missed ray is left out). Three points per array when all hit.
std::vector<std::vector<GeoTimePoint>> footprintAt(const GuidancePlan& plan,
                                                   const GuidanceSample& sample,
                                                   double height_m);

}  // namespace vizir
