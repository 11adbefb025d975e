// Sliding least-squares polynomial smoothing over overlapping segments (001, "animation": the
// telemetry arrays are cut into segments of various lengths that overlap their neighbours by
// 7 samples, each fitted by least squares; 7th-order polynomials on routes).
//
// Our segment choice (001 says "algorithmically assigned" and no more): segments start at the
// nominal span; a segment whose fit does not explain its samples down to the noise is halved,
// down to `minPoints()`, so that a slew's acceleration switch gets its own short segments. Not
// explaining: normalised residual RMS above `fit_tolerance`, or a model misfit (bias) seen as
// correlation of consecutive residuals, over the segment above `bias_tolerance` or over any
// `bias_window` above `local_bias_tolerance`, or two adjacent samples rejected. (The RMS test
// alone let 120 s fits across a slew's end through with a bias of ~1 sigma, locally ~10 sigma,
// whose misfit samples were then rejected as outliers.) A segment that cannot be fitted even at the
// minimum length (sparse samples: an orbit sampled hourly) is kept unsmoothed (its raw samples).
// Robust rejection inside each fit: a sample whose normalised residual norm exceeds
// `outlier_threshold` (residuals divided by the channel's noise sigma) is excluded and the
// segment refitted, the worst one first, one per pass; rejected samples are excluded everywhere.
// A burst of consecutive bad samples is not told from a misfit: its segments shrink to the
// minimum length and keep their raw samples (single outliers are rejected).
#pragma once

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "core/math/polynomial_fit.hpp"

namespace vizir {

struct SlidingOptions {
  int degree = 7;
  int overlap = 7;           ///< samples shared by consecutive segments (001)
  double span_s = 120.0;     ///< nominal segment length
  double fit_tolerance = 2.0;
  double outlier_threshold = 8.0;
  double bias_tolerance = 0.5;        ///< largest model misfit over a segment, in noise sigmas
  int bias_window = 8;                ///< consecutive pairs of samples of the local misfit test
  double local_bias_tolerance = 1.0;  ///< largest misfit over such a window, in noise sigmas
  int minPoints() const { return std::max(2 * (degree + 1), 2 * overlap + 2); }
};

struct SlidingSegment {
  size_t begin = 0, end = 0;  ///< samples [begin, end)
  bool smoothed = false;      ///< false: the raw samples stand
  PolynomialFit fit;
  double rms_normalised = 0.0;
};

struct SlidingFit {
  std::vector<SlidingSegment> segments;  ///< consecutive ones share `overlap` samples
  std::vector<char> outlier;             ///< per sample
};

/// `local(b, e)` returns the (e - b) x m values of samples [b, e) in the coordinates to fit
/// (for attitude, MRPs relative to the segment's reference); noise_sigma (m) scales residuals.
SlidingFit slidingLeastSquares(const std::vector<double>& t_s,
                               const std::function<Eigen::MatrixXd(size_t, size_t)>& local,
                               const Eigen::VectorXd& noise_sigma, const SlidingOptions& options);

/// Weight of the later segment for sample i inside the overlap [later.begin, earlier.end):
/// a linear ramp (k + 1) / (overlap + 1).
double overlapWeight(size_t i, const SlidingSegment& earlier, const SlidingSegment& later);

/// Robust noise sigma of one channel from 8th differences: 1.4826 MAD / sqrt(12870) (for white
/// noise var(D^8 x) = C(16, 8) sigma^2 = 12870 sigma^2; a smooth signal's 8th difference is
/// negligible when sampled densely, e.g. 2e-3 m for a LEO position every 60 s). x: the
/// channel's samples in time order (one channel at a time: a day's samples are not copied as a
/// matrix); 0 if fewer than 9.
double noiseSigmaFromDifferences(const std::vector<double>& x);

}  // namespace vizir
