// The windows in which a target can be imaged: every interval of [t0, t1] in which
// each of the target's points (target_sight.hpp) is above its horizon and within
// spacecraft.max_off_nadir_deg of the geocentric nadir, and the Sun stands at least
// imaging.min_sun_elevation_deg above each point's horizon.
//
// No window is missed between samples: the central angle between the spacecraft and the
// target's centre is sampled every `searchStep_s` (a quarter of the time the sub-satellite point
// takes to cross the reach's diameter, 2 lambda / n: lambda the central angle of the field of
// regard's edge, n the orbit's angular rate; clamped to [1, 60] s), so that each pass's closest
// approach is a sampled local minimum; each one is refined by Brent's method, and the off-nadir
// minimum near it by Brent again. A pass whose minimum is within reach gives a window whose edges
// are found by bisection (stepping out from the minimum until the target is out of sight) to
// kEdgeTolerance_s. The Sun's condition is then applied inside each window: its elevation is
// sampled every 10 s (it changes by < 0.3 deg a minute, so it cannot dip between samples)
// and its crossings bisected to the same tolerance.
#pragma once

#include <vector>

#include "core/guidance/guidance_environment.hpp"
#include "core/opportunity/target_sight.hpp"
#include "core/util/progress.hpp"

namespace vizir {

constexpr double kEdgeTolerance_s = 0.01;

struct WindowLimits {
  double max_off_nadir_deg = 60.0;
  double min_sun_elevation_deg = 10.0;
};

struct ImagingWindow {
  double t0_s = 0.0, t1_s = 0.0;
  double min_off_nadir_deg = 0.0;   ///< the worst point's off-nadir angle at its least
  double t_min_off_nadir_s = 0.0;   ///< when
  double sun_elevation_deg = 0.0;   ///< at the target's centre, at the window's middle
};

/// The sampling step of the closest approaches for the orbit at t (see above).
double searchStep_s(const GuidanceEnvironment& env, double max_off_nadir_deg, double t_s);

/// Every window of [t0, t1] (inside the environment's span), in time order.
std::vector<ImagingWindow> imagingWindows(const GuidanceEnvironment& env, const TargetSight& sight,
                                          const WindowLimits& limits, double t0_s, double t1_s);

}  // namespace vizir
