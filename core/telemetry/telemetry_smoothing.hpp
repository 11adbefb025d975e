// Second replay step: the sliding least-squares smoothing of 001 (core/math/
// sliding_least_squares.hpp) applied to one gap-free run of positions or attitudes.
//  - Positions: r and v fitted together (6 columns, each scaled by its noise sigma from 8th
//    differences, floors 1 mm and 1 um/s), 7th-order polynomials, nominal span 600 s. Only when
//    the sampling is dense for the orbit (mean motion x period <= 0.2 rad, i.e. <= ~3 min in
//    LEO); sparser orbits are left to the orbit-aware interpolation (orbit_blend.hpp).
//  - Attitudes: 7th-order polynomials of the MRP relative to each segment's middle sample
//    (001: route segments by 7th-order MRP polynomials; a slew gets its own shorter segments by
//    the residual tests), nominal span 120 s, noise floor 1e-7 per MRP component (0.08 arcsec).
// Overlaps of 7 samples are blended by a linear ramp. Rejected samples (outliers) are reported
// with their time and their distance from the fit; their smoothed value is the fit's.
#pragma once

#include <functional>
#include <vector>

#include "core/telemetry/attitude_spline.hpp"
#include "core/telemetry/telemetry_clean.hpp"

namespace vizir {

struct SmoothingOptions {
  double position_span_s = 600.0;
  double attitude_span_s = 120.0;
};

/// Smooths the run's samples [b, e) of `series` IN PLACE (r, and v from the fit of v, or of the
/// derivative of r's fit when the series has no velocity; a day of samples is not copied).
/// Returns whether any segment was smoothed; outliers are appended to `events`. `progress`,
/// when given, is called with the index (in `series`) the fit has reached, before each segment.
bool smoothPositions(PositionSeries& series, size_t b, size_t e, const SmoothingOptions& o,
                     std::vector<ReplayEvent>& events, const std::function<void(size_t)>& progress = {});

struct SmoothedAttitudes {
  std::vector<AttitudeKinematicState> x;
  bool smoothed = false;
};
/// The raw samples [b, e) with rates from central differences (one-sided at the ends): what
/// stands where nothing is smoothed.
SmoothedAttitudes rawAttitudes(const AttitudeSeries& series, size_t b, size_t e);
SmoothedAttitudes smoothAttitudes(const AttitudeSeries& series, size_t b, size_t e,
                                  const SmoothingOptions& o, std::vector<ReplayEvent>& events,
                                  const std::function<void(size_t)>& progress = {});

}  // namespace vizir
