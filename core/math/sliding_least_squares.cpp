#include "core/math/sliding_least_squares.hpp"

#include <algorithm>
#include <cmath>

namespace vizir {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  return v[mid];
}

/// Model misfit (bias) of a fit, seen in its residuals: those of a fit that explains its
/// samples are white; those of a polynomial that cannot follow the motion (a slew's kink) are
/// smooth, so the mean product of consecutive normalised residuals estimates the squared bias
/// whatever the noise sigma's accuracy. Tested over the whole segment and over every window of
/// `bias_window` pairs (a misfit at one end is diluted in the whole). Two adjacent rejected
/// samples are a misfit too: an outlier stands alone, a misfit rejects runs of good samples
/// and then passes the other tests on the rest (seen at a slew's start, 1 Hz, noise-free).
bool misfit(const std::vector<double>& t, const Eigen::MatrixXd& y, const std::vector<char>& use,
            const SlidingSegment& seg, const Eigen::VectorXd& sigma, const SlidingOptions& o) {
  const size_t n = t.size();
  std::vector<double> prod;  // r_k . r_k+1 / m over consecutive used samples
  Eigen::VectorXd prev, value, r;
  bool have_prev = false;
  for (size_t i = 0; i < n; ++i) {
    if (!use[i]) {
      if (i + 1 < n && !use[i + 1]) return true;
      continue;
    }
    seg.fit.value(t[i], value);
    r = (y.row(static_cast<Eigen::Index>(i)).transpose() - value).cwiseQuotient(sigma);
    if (have_prev) prod.push_back(r.dot(prev) / double(r.size()));
    prev = r;
    have_prev = true;
  }
  if (prod.empty()) return false;
  const double m = double(y.cols()), pairs = double(prod.size());
  double sum = 0.0;
  for (double p : prod) sum += p;
  // White residuals: mean 0, standard deviation 1 / sqrt(m pairs); the limits sit >= 5 of them.
  if (sum / pairs > std::max(o.bias_tolerance * o.bias_tolerance, 5.0 / std::sqrt(m * pairs))) return true;
  const size_t w = static_cast<size_t>(o.bias_window);
  if (prod.size() < w) return false;
  const double local = std::max(o.local_bias_tolerance * o.local_bias_tolerance, 5.0 / std::sqrt(m * double(w)));
  double win = 0.0;
  for (size_t k = 0; k < prod.size(); ++k) {
    win += prod[k];
    if (k >= w) win -= prod[k - w];
    if (k + 1 >= w && win / double(w) > local) return true;
  }
  return false;
}

/// Fits [b, e) with robust rejection; marks rejected samples in `outlier`, the flags of
/// samples [b, e) (not of the whole series: a copy per segment would make the fit quadratic).
SlidingSegment fitOne(const std::vector<double>& t_s, const Eigen::MatrixXd& y, size_t b,
                      const Eigen::VectorXd& sigma, const SlidingOptions& o,
                      std::vector<char>& outlier) {
  const size_t n = static_cast<size_t>(y.rows());
  const std::vector<double> t(t_s.begin() + static_cast<std::ptrdiff_t>(b),
                              t_s.begin() + static_cast<std::ptrdiff_t>(b + n));
  std::vector<char> use(n);
  for (size_t i = 0; i < n; ++i) use[i] = outlier[i] ? 0 : 1;
  SlidingSegment seg;
  seg.begin = b;
  seg.end = b + n;
  // One sample rejected per pass, the worst (an outlier also pulls the fit towards it, so its
  // neighbours' residuals are inflated until it is gone); refit after each.
  const int max_passes = 1 + static_cast<int>(n / 8);
  Eigen::VectorXd value, r;  // one buffer each for every sample
  for (int pass = 0; pass < max_passes; ++pass) {
    seg.fit = fitPolynomial(t, y, use, o.degree);
    double worst = 0.0, sum2 = 0.0;
    size_t worst_i = n, used = 0;
    for (size_t i = 0; i < n; ++i) {
      if (!use[i]) continue;
      seg.fit.value(t[i], value);
      r = (y.row(static_cast<Eigen::Index>(i)).transpose() - value).cwiseQuotient(sigma);
      const double rn = r.norm();
      sum2 += r.squaredNorm();
      ++used;
      if (rn > worst) worst = rn, worst_i = i;
    }
    const double dof = std::max(1.0, double(used) - double(o.degree + 1)) * double(y.cols());
    seg.rms_normalised = std::sqrt(sum2 / dof);
    if (worst_i == n || worst <= o.outlier_threshold || used <= static_cast<size_t>(o.degree) + 2) break;
    use[worst_i] = 0;
  }
  seg.smoothed = seg.rms_normalised <= o.fit_tolerance && !misfit(t, y, use, seg, sigma, o);
  if (seg.smoothed)
    for (size_t i = 0; i < n; ++i)
      if (!use[i]) outlier[i] = 1;
  return seg;
}

}  // namespace

SlidingFit slidingLeastSquares(const std::vector<double>& t_s,
                               const std::function<Eigen::MatrixXd(size_t, size_t)>& local,
                               const Eigen::VectorXd& noise_sigma, const SlidingOptions& o) {
  SlidingFit out;
  const size_t n = t_s.size();
  out.outlier.assign(n, 0);
  const size_t min_pts = static_cast<size_t>(o.minPoints());
  const size_t ov = static_cast<size_t>(o.overlap);
  if (n < min_pts) {
    if (n > 0) out.segments.push_back(SlidingSegment{0, n, false, {}, 0.0});
    return out;
  }
  const double period = (t_s.back() - t_s.front()) / double(n - 1);
  const size_t nominal = std::max(min_pts, static_cast<size_t>(std::lround(o.span_s / period)) + 1);
  size_t length = nominal, b = 0;
  for (;;) {
    size_t e = std::min(n, b + length);
    if (n - e < min_pts) e = n;  // no short tail segment
    const auto first = out.outlier.begin() + static_cast<std::ptrdiff_t>(b);
    std::vector<char> trial(first, first + static_cast<std::ptrdiff_t>(e - b));
    SlidingSegment seg = fitOne(t_s, local(b, e), b, noise_sigma, o, trial);
    if (!seg.smoothed && e - b >= 2 * min_pts) {
      length = std::max(min_pts, (e - b) / 2);
      continue;
    }
    std::copy(trial.begin(), trial.end(), first);
    out.segments.push_back(std::move(seg));
    if (e == n) break;
    b = e - ov;
    length = std::min(nominal, 2 * length);
  }
  return out;
}

double overlapWeight(size_t i, const SlidingSegment& earlier, const SlidingSegment& later) {
  const double width = double(earlier.end - later.begin) + 1.0;
  return std::clamp(double(i - later.begin + 1) / width, 0.0, 1.0);
}

double noiseSigmaFromDifferences(const std::vector<double>& x) {
  const size_t n = x.size();
  if (n < 9) return 0.0;
  static const double c[9] = {1, -8, 28, -56, 70, -56, 28, -8, 1};  // sum of squares 12870
  std::vector<double> d(n - 8);
  for (size_t i = 0; i + 8 < n; ++i) {
    double sum = 0.0;
    for (int k = 0; k < 9; ++k) sum += c[k] * x[i + static_cast<size_t>(k)];
    d[i] = std::abs(sum);
  }
  return 1.4826 * median(std::move(d)) / std::sqrt(12870.0);
}

}  // namespace vizir
