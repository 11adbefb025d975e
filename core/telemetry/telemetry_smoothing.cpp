#include "core/telemetry/telemetry_smoothing.hpp"

#include <cmath>
#include <cstdio>
#include <map>

#include "core/earth/constants.hpp"
#include "core/math/mrp_body.hpp"
#include "core/math/sliding_least_squares.hpp"

namespace vizir {
namespace {

/// The times of samples [b, e): the series' own when that is all of it (no copy of a long run).
const std::vector<double>& runTimes(const std::vector<double>& t, size_t b, size_t e, std::vector<double>& copy) {
  if (b == 0 && e == t.size()) return t;
  copy.assign(t.begin() + static_cast<std::ptrdiff_t>(b), t.begin() + static_cast<std::ptrdiff_t>(e));
  return copy;
}

/// distance(i): sample i's distance from its smoothed value (computed for the outliers only).
template <class Distance>
void reportOutliers(const SlidingFit& fit, const std::vector<double>& t, const std::vector<int>& line,
                    size_t b, Distance distance, const char* what, std::vector<ReplayEvent>& events) {
  for (size_t i = 0; i < fit.outlier.size(); ++i)
    if (fit.outlier[i]) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s outlier rejected: %.6g %s from the smoothed value", what,
                    distance(i), what[0] == 'p' ? "m" : "arcsec");
      events.push_back({t[i], line[b + i], buf, false, ReplayEventKind::Outlier});
    }
}

/// For each sample, the segments covering it and the later one's weight (overlaps).
template <class Eval, class Blend>
void blendSegments(const SlidingFit& fit, size_t n, Eval eval, Blend blend) {
  for (size_t s = 0; s < fit.segments.size(); ++s) {
    const SlidingSegment& seg = fit.segments[s];
    const size_t from = s == 0 ? seg.begin : fit.segments[s - 1].end;
    const size_t to = s + 1 < fit.segments.size() ? fit.segments[s + 1].begin : seg.end;
    for (size_t i = from; i < to && i < n; ++i) eval(seg, i);
    if (s + 1 < fit.segments.size()) {
      const SlidingSegment& next = fit.segments[s + 1];
      for (size_t i = next.begin; i < seg.end; ++i) blend(seg, next, i, overlapWeight(i, seg, next));
    }
  }
}

}  // namespace

bool smoothPositions(PositionSeries& series, size_t b, size_t e, const SmoothingOptions& o,
                     std::vector<ReplayEvent>& events, const std::function<void(size_t)>& progress) {
  const size_t n = e - b;
  SlidingOptions so;
  so.span_s = o.position_span_s;
  if (n < static_cast<size_t>(so.minPoints())) return false;
  std::vector<double> t_copy;
  const std::vector<double>& t = runTimes(series.t_s, b, e, t_copy);
  // The run's samples: raw until the blend below overwrites them, each once, in increasing
  // order, from the fits (done first) and that sample's own raw value only.
  StateRvEci* x = series.x.data() + b;
  const double period = (t.back() - t.front()) / double(n - 1);
  const double r = x[n / 2].r_m.norm();
  if (std::sqrt(kEarthMu_m3_s2 / (r * r * r)) * period > 0.2) return false;  // too sparse
  const int m = series.velocity ? 6 : 3;
  // Samples [sb, se) of the run as rows (r, or r and v): built per segment, not kept for all.
  auto rows = [&](size_t sb, size_t se) {
    Eigen::MatrixXd y(static_cast<Eigen::Index>(se - sb), m);
    for (size_t i = sb; i < se; ++i) {
      y.row(static_cast<Eigen::Index>(i - sb)).head<3>() = x[i].r_m.transpose();
      if (m == 6) y.row(static_cast<Eigen::Index>(i - sb)).tail<3>() = x[i].v_m_s.transpose();
    }
    return y;
  };
  Eigen::VectorXd sigma(m);
  std::vector<double> channel(n);
  for (int j = 0; j < m; ++j) {
    for (size_t i = 0; i < n; ++i) channel[i] = j < 3 ? x[i].r_m[j] : x[i].v_m_s[j - 3];
    sigma(j) = std::max(noiseSigmaFromDifferences(channel), j < 3 ? 1e-3 : 1e-6);
  }
  std::vector<double>().swap(channel);
  const SlidingFit fit = slidingLeastSquares(
      t, [&](size_t sb, size_t se) {
        if (progress) progress(b + sb);
        return rows(sb, se);
      },
      sigma, so);
  auto state = [&](const SlidingSegment& seg, size_t i) {
    if (!seg.smoothed) return x[i];  // still raw
    const Eigen::VectorXd p = seg.fit.value(t[i]), d = seg.fit.derivative(t[i]);
    return StateRvEci{p.head<3>(), m == 6 ? Eigen::Vector3d(p.tail<3>()) : Eigen::Vector3d(d.head<3>())};
  };
  std::map<size_t, double> moved_m;  // the outliers' distances from their smoothed values
  auto put = [&](size_t i, const StateRvEci& s) {
    if (fit.outlier[i]) moved_m[i] = (x[i].r_m - s.r_m).norm();
    x[i] = s;
  };
  blendSegments(
      fit, n, [&](const SlidingSegment& seg, size_t i) { put(i, state(seg, i)); },
      [&](const SlidingSegment& a, const SlidingSegment& c, size_t i, double w) {
        const StateRvEci sa = state(a, i), sc = state(c, i);
        put(i, StateRvEci{(1.0 - w) * sa.r_m + w * sc.r_m, (1.0 - w) * sa.v_m_s + w * sc.v_m_s});
      });
  bool smoothed = false;
  for (const SlidingSegment& seg : fit.segments) smoothed |= seg.smoothed;
  reportOutliers(fit, t, series.line, b, [&](size_t i) { return moved_m.at(i); }, "position", events);
  return smoothed;
}

namespace {

/// Sample b + i of the run [b, e) as it stands unsmoothed: its attitude, and the rate by
/// central differences (one-sided at the run's ends).
AttitudeKinematicState rawAttitude(const AttitudeSeries& series, size_t b, size_t e, size_t i) {
  const size_t n = e - b;
  const auto& q = series.q_body_from_eci;
  AttitudeKinematicState a;
  a.q_body_from_eci = q[b + i];
  if (n >= 2) {
    const size_t i0 = i == 0 ? 0 : i - 1, i1 = i + 1 == n ? n - 1 : i + 1;
    a.w_body_eci_rad_s = rateBetween(q[b + i0], q[b + i1], series.t_s[b + i1] - series.t_s[b + i0]);
  }
  return a;
}

}  // namespace

SmoothedAttitudes rawAttitudes(const AttitudeSeries& series, size_t b, size_t e) {
  SmoothedAttitudes out;
  out.x.resize(e - b);
  for (size_t i = 0; i < e - b; ++i) out.x[i] = rawAttitude(series, b, e, i);
  return out;
}

SmoothedAttitudes smoothAttitudes(const AttitudeSeries& series, size_t b, size_t e,
                                  const SmoothingOptions& o, std::vector<ReplayEvent>& events,
                                  const std::function<void(size_t)>& progress) {
  SmoothedAttitudes out = rawAttitudes(series, b, e);  // what stands where nothing is smoothed
  const size_t n = e - b;
  std::vector<double> t_copy;
  const std::vector<double>& t = runTimes(series.t_s, b, e, t_copy);
  const Eigen::Quaterniond* q = series.q_body_from_eci.data() + b;  // the run's samples
  SlidingOptions so;
  so.span_s = o.attitude_span_s;
  if (n < static_cast<size_t>(so.minPoints())) return out;
  // Noise: 8th differences of the MRP relative to the run's middle sample, per 9-sample window
  // relative to its own first sample (stays valid through large rotations).
  Eigen::MatrixXd win(9, 3);
  std::vector<double> est;
  for (size_t i = 0; i + 9 <= n; i += 9) {
    for (size_t k = 0; k < 9; ++k)
      win.row(static_cast<Eigen::Index>(k)) = mrp_body::mrpFromQuat(q[i + k] * q[i].conjugate()).transpose();
    Eigen::VectorXd d = Eigen::VectorXd::Zero(3);
    static const double c[9] = {1, -8, 28, -56, 70, -56, 28, -8, 1};
    for (size_t k = 0; k < 9; ++k) d += c[k] * win.row(static_cast<Eigen::Index>(k)).transpose();
    est.push_back(d.norm() / std::sqrt(3.0 * 12870.0));
  }
  std::nth_element(est.begin(), est.begin() + static_cast<std::ptrdiff_t>(est.size() / 2), est.end());
  // median of |D^8| over 3 components: rms-like, scaled to one component's sigma (chi_3 median 1.538 / sqrt 3)
  const double s_est = est[est.size() / 2] * std::sqrt(3.0) / 1.538;
  // Floor: 1e-7 per MRP component, 0.08 arcsec of rotation per axis, well below any star
  // tracker's noise (~1-10 arcsec): noise-free telemetry is fitted to that level, and a sample
  // must be > 0.6 arcsec from the fit to be rejected (not a fit's rounding or tiny misfit).
  const Eigen::VectorXd sigma = Eigen::VectorXd::Constant(3, std::max(s_est, 1e-7));
  auto ref = [&](const SlidingSegment& seg) { return q[(seg.begin + seg.end) / 2]; };
  const SlidingFit fit = slidingLeastSquares(
      t,
      [&](size_t sb, size_t se) {
        if (progress) progress(b + sb);
        const Eigen::Quaterniond r = q[(sb + se) / 2];
        Eigen::MatrixXd y(static_cast<Eigen::Index>(se - sb), 3);
        for (size_t i = sb; i < se; ++i)
          y.row(static_cast<Eigen::Index>(i - sb)) = mrp_body::mrpFromQuat(q[i] * r.conjugate()).transpose();
        return y;
      },
      sigma, so);
  auto state = [&](const SlidingSegment& seg, size_t i) {
    if (!seg.smoothed) return rawAttitude(series, b, e, i);
    const Eigen::Vector3d s = seg.fit.value(t[i]), sd = seg.fit.derivative(t[i]);
    AttitudeKinematicState a;
    a.q_body_from_eci = mrp_body::quatFromMrp(s) * ref(seg);
    a.w_body_eci_rad_s = mrp_body::angularVelocityFromMrpRate(s, sd);
    return a;
  };
  blendSegments(
      fit, n, [&](const SlidingSegment& seg, size_t i) { out.x[i] = state(seg, i); },
      [&](const SlidingSegment& a, const SlidingSegment& c, size_t i, double w) {
        const AttitudeKinematicState sa = state(a, i);
        AttitudeKinematicState sc = state(c, i);
        if (sa.q_body_from_eci.coeffs().dot(sc.q_body_from_eci.coeffs()) < 0.0)
          sc.q_body_from_eci.coeffs() = -sc.q_body_from_eci.coeffs();
        out.x[i].q_body_from_eci = sa.q_body_from_eci.slerp(w, sc.q_body_from_eci);
        out.x[i].w_body_eci_rad_s = (1.0 - w) * sa.w_body_eci_rad_s + w * sc.w_body_eci_rad_s;
      });
  for (const SlidingSegment& seg : fit.segments) out.smoothed |= seg.smoothed;
  reportOutliers(
      fit, t, series.line, b,
      [&](size_t i) { return q[i].angularDistance(out.x[i].q_body_from_eci) * 206264.80624709636; },
      "attitude", events);
  return out;
}

}  // namespace vizir
