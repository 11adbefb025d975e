// Curvature of a `curve` route being drawn or edited (the map marks it "red where ... beyond the
// curvature limit"): the geodesic curvature of the route's spline (core/route/spline_route.hpp,
// the curve the guidance follows) sampled along each span between consecutive user points,
// against 000 eq 12's limit (routeCurvatureLimit_1_m: the camera's focal length and image speed,
// the spacecraft's torque limit and inertia) with the range rho the guidance uses (buildCurve in
// core/guidance/path_segments.cpp): the spacecraft's radius at the route's start minus the
// route's first point's. Without a computed orbit covering the start, rho is estimated as the
// orbit's altitude (circular and sun-synchronous orbits) or a - R_e (Keplerian) minus the route
// height. Only curve routes have marks: orthodromic legs are geodesics (zero curvature).
// Cost: one spline and 8 curvature samples a span, ~1 ms for a route of ten points.
#pragma once

#include <optional>
#include <vector>

#include "core/guidance/guidance_environment.hpp"
#include "core/mission/mission.hpp"

namespace vizir {

struct CurvatureSpan {
  double max_curvature_1_m = 0.0;  ///< max |kappa_g| over the span
  bool beyond = false;             ///< max_curvature_1_m > the limit
  /// The spline between the two points (kSplinePathSamples + 1 places, ends included): the map
  /// draws the curve the guidance follows, not the chord.
  std::vector<LatLonDeg> path_deg;
};

struct RouteCurvatureMarks {
  double limit_1_m = 0.0;
  double range_m = 0.0;              ///< rho of eq 12
  std::vector<CurvatureSpan> spans;  ///< span i joins points i and i + 1
  bool anyBeyond() const;
  /// The span of largest curvature.
  int worstSpan() const;
};

constexpr int kCurvatureSamplesPerSpan = 8;
constexpr int kSplinePathSamples = 16;

/// Marks for `points` of route `spec` (the document's or the drag preview's points); nullopt
/// for other kinds, fewer than three points, points too close for a spline, or no range.
/// `env` (may be null) is the computed orbit over [span_t0_s, span_t1_s].
std::optional<RouteCurvatureMarks> routeCurvatureMarks(const Mission& mission, const RouteSpec& spec,
                                                       const std::vector<LatLonDeg>& points,
                                                       const GuidanceEnvironment* env, double span_t0_s,
                                                       double span_t1_s);

}  // namespace vizir
