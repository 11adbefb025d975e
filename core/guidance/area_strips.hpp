// `area` routes (001 fig 1c): a polygon covered by parallel orthodromic strips.
//
// Geometry, in the azimuthal equidistant projection about the polygon's centroid (GeographicLib,
// geodesics through the centre are straight; distortion ~ (d/R)^2 / 6, 5e-5 at 100 km):
// - strips run along the ground track's direction at the closest approach to the centroid;
// - strip width w = 2 lambda / f times the slant range at the closest approach (lambda the
//   reference array's half length: its swath), spacing w (1 - strip_overlap); N strips centred on
//   the polygon's across-track extent, widened by 5% of w on both sides, so that
//   (N - 1) spacing + w covers it;
// - each strip's ends: the along-track extent of the polygon clipped to the strip's band
//   [c - w/2, c + w/2], plus 1 km at both ends.
// Time: the strips are imaged one after the other from the left (seen along the flight) to the
// right, each started as soon as the slew from the previous one allows, in whichever direction
// ends it earlier (flying a strip against the previous one turns the yaw by 180 deg: route
// following keeps the image moving along +X, so "alternating" is tried, not assumed). The first
// strip starts at start_s or later, so that the imaging is centred on the closest approach; the
// slew time in that centring is re-estimated from each failed attempt. All must end within
// start_s + duration_s [kDefaultAreaWindow_s].
#pragma once

#include <vector>

#include "core/guidance/path_segments.hpp"

namespace vizir {

constexpr double kDefaultAreaWindow_s = 900.0;

struct StripPlan {
  LatLonDeg from, to;  ///< in the flight direction
  double width_m = 0.0;
};

/// The strips of route k, in their imaging order (all in the flight direction), and the time of
/// closest approach used for their direction.
std::vector<StripPlan> planStrips(const SegmentContext& ctx, int route_index, double* t_closest_s = nullptr);

std::vector<RouteGuidance> buildAreaStrips(const SegmentContext& ctx, int route_index);

/// Time of the spacecraft's closest approach to p (ECEF) in [t0, t1] (5 s scan, golden section).
double closestApproach_s(const GuidanceEnvironment& env, const Eigen::Vector3d& p_ecef_m,
                         double t0_s, double t1_s);

}  // namespace vizir
