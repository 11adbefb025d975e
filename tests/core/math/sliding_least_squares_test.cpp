// Sliding least squares' misfit tests: white noise on a smooth motion keeps the nominal
// segments (no false misfit over many seeds), a kink (an acceleration switch, as at a slew's
// end) buried in that noise is found and gets short segments, and no sample is rejected.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "core/math/sliding_least_squares.hpp"

namespace vizir {
namespace {

SlidingFit fitSeries(double accel_switch, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<double> t;
  Eigen::MatrixXd y(600, 3);
  for (int i = 0; i < 600; ++i) {
    t.push_back(i);
    const double u = i - 300.0, kink = u > 0.0 ? 0.5 * accel_switch * u * u : 0.0;  // C1, not C2
    for (int j = 0; j < 3; ++j) y(i, j) = 0.01 * u * (j + 1) + 1e-5 * std::sin(0.01 * u) + kink + n01(rng);
  }
  SlidingOptions o;  // 120 s nominal at 1 Hz: 121 samples
  return slidingLeastSquares(t, [&](size_t b, size_t e) { return Eigen::MatrixXd(y.middleRows(b, e - b)); },
                             Eigen::VectorXd::Constant(3, 1.0), o);
}

TEST(SlidingLeastSquares, WhiteNoiseKeepsNominalSegments) {
  int halved = 0, segments = 0;
  for (unsigned seed = 1; seed <= 200; ++seed) {
    const SlidingFit f = fitSeries(0.0, seed);
    segments += static_cast<int>(f.segments.size());
    for (const SlidingSegment& s : f.segments) {
      EXPECT_TRUE(s.smoothed) << seed;
      if (s.end < 600) halved += s.end - s.begin < 121;
    }
    for (char c : f.outlier) EXPECT_FALSE(c) << seed;
  }
  std::printf("[ figures ] white noise: %d of %d segments halved by a false misfit\n", halved, segments);
  EXPECT_LE(halved, segments / 100);
}

TEST(SlidingLeastSquares, KinkInTheNoiseGetsShortSegments) {
  // 0.5 sigma/s^2: a 121-sample degree-7 fit across the switch misses it by 1.55 sigma RMS,
  // 4.5 sigma at worst (noise-free), yet its residual RMS, sqrt(1 + 1.55^2) = 1.84 sigma, stays
  // below fit_tolerance = 2: the RMS test alone accepted it.
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const SlidingFit f = fitSeries(0.5, seed);
    size_t covering = 0;
    for (const SlidingSegment& s : f.segments)
      if (s.begin < 300 && s.end > 301) covering = std::max(covering, s.end - s.begin);
    EXPECT_LT(covering, 121u) << seed;
    for (char c : f.outlier) EXPECT_FALSE(c) << seed;
  }
}

}  // namespace
}  // namespace vizir
