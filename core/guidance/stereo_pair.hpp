// `stereo` routes (001): one target seen twice, before and after the closest approach, with the
// given convergence angle gamma between the two lines of sight at the target.
//
// With T the target (ECEF) and t_c the closest approach in [start_s, start_s + window], the two
// looks are at t_c -+ d, d solved by bisection so that angle(r(t_c - d) - T, r(t_c + d) - T) =
// gamma (symmetric looks: equal and opposite along-track obliquity). Each look is a short
// route-following segment (kStereoSegment_m, along the ground track through the target) timed
// so that the target itself is on the boresight exactly at its look time; a slew joins them.
#pragma once

#include <vector>

#include "core/guidance/path_segments.hpp"

namespace vizir {

constexpr double kDefaultStereoWindow_s = 900.0;
constexpr double kStereoSegment_m = 20000.0;

struct StereoTimes {
  double closest_s = 0.0;
  double first_s = 0.0, second_s = 0.0;  ///< the two looks
};

StereoTimes planStereo(const SegmentContext& ctx, int route_index);

/// The two segments and the slew; each segment's target time in *look_times_s if given.
std::vector<RouteGuidance> buildStereoPair(const SegmentContext& ctx, int route_index,
                                           std::vector<double>* look_times_s = nullptr);

}  // namespace vizir
