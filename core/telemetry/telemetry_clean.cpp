#include "core/telemetry/telemetry_clean.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <utility>

namespace vizir {
namespace {

std::string fmt(const char* f, double a, double b = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

/// The indices `keep` (moved in: no copy of a day's indices) sorted by their samples' time
/// (stable), with the out-of-order ones reported.
std::vector<size_t> sortedIndices(const Telemetry& tm, std::vector<size_t> keep,
                                  const char* block, std::vector<ReplayEvent>& events) {
  std::vector<size_t> idx = std::move(keep);
  size_t disorder = 0;
  int first_line = 0;
  double first_t = 0.0;
  for (size_t i = 1; i < idx.size(); ++i)
    if (tm.samples[idx[i]].t_s < tm.samples[idx[i - 1]].t_s) {
      if (disorder++ == 0) first_line = tm.samples[idx[i]].line, first_t = tm.samples[idx[i]].t_s;
    }
  if (disorder == 0) return idx;  // in order already (a stable sort would leave it as it is)
  std::stable_sort(idx.begin(), idx.end(),
                   [&](size_t a, size_t b) { return tm.samples[a].t_s < tm.samples[b].t_s; });
  if (disorder)
    events.push_back({first_t, first_line,
                      std::string(block) + ": " + std::to_string(disorder) +
                          " sample(s) out of time order, sorted (the first at this line)",
                      false, ReplayEventKind::OutOfOrder, disorder});
  return idx;
}

}  // namespace

PositionSeries cleanPositions(const Telemetry& tm, std::vector<ReplayEvent>& events) {
  PositionSeries out;
  std::vector<size_t> keep;
  keep.reserve(tm.samples.size());  // no growth copies
  size_t without_v = 0;
  for (size_t i = 0; i < tm.samples.size(); ++i) {
    const TelemetrySample& s = tm.samples[i];
    if (!s.has_position) continue;
    if (!s.r_eci_m.allFinite() || (s.has_velocity && !s.v_eci_m_s.allFinite()) || !std::isfinite(s.t_s)) {
      events.push_back({s.t_s, s.line, "position: NaN or infinite value, sample dropped", false,
                        ReplayEventKind::Dropped});
      continue;
    }
    without_v += s.has_velocity ? 0 : 1;
    keep.push_back(i);
  }
  out.velocity = without_v == 0;
  if (without_v && without_v < keep.size())
    events.push_back({0.0, 0, "position: " + std::to_string(without_v) +
                                  " sample(s) without velocity: velocities ignored, taken from the spline",
                      true, ReplayEventKind::NoVelocity, without_v});
  out.t_s.reserve(keep.size());  // exact sizes: no growth slack on days of samples
  out.x.reserve(keep.size());
  out.line.reserve(keep.size());
  for (size_t i : sortedIndices(tm, std::move(keep), "position", events)) {
    const TelemetrySample& s = tm.samples[i];
    if (!out.t_s.empty() && s.t_s - out.t_s.back() < 1e-9) {
      const bool same = (s.r_eci_m - out.x.back().r_m).norm() < 1e-9 &&
                        (!out.velocity || (s.v_eci_m_s - out.x.back().v_m_s).norm() < 1e-12);
      events.push_back({s.t_s, s.line,
                        same ? "position: duplicate time, repeated sample dropped"
                             : fmt("position: duplicate time with a different state (%.3f m away), "
                                   "the first sample kept (line %.0f)",
                                   (s.r_eci_m - out.x.back().r_m).norm(), out.line.back()),
                        false, same ? ReplayEventKind::Duplicate : ReplayEventKind::Conflict});
      continue;
    }
    out.t_s.push_back(s.t_s);
    out.x.push_back(StateRvEci{s.r_eci_m, out.velocity ? s.v_eci_m_s : Eigen::Vector3d::Zero()});
    out.line.push_back(s.line);
  }
  return out;
}

AttitudeSeries cleanAttitudes(const Telemetry& tm, std::vector<ReplayEvent>& events) {
  AttitudeSeries out;
  std::vector<size_t> keep;
  keep.reserve(tm.samples.size());  // no growth copies
  size_t renormalised = 0, flips = 0;
  for (size_t i = 0; i < tm.samples.size(); ++i) {
    const TelemetrySample& s = tm.samples[i];
    if (!s.has_attitude) continue;
    const double norm = s.q_body_from_eci.norm();
    if (!s.q_body_from_eci.coeffs().allFinite() || !std::isfinite(s.t_s) || !(norm > 1e-6)) {
      events.push_back({s.t_s, s.line, "attitude: NaN, infinite or zero quaternion, sample dropped", false,
                        ReplayEventKind::Dropped});
      continue;
    }
    if (std::abs(norm - 1.0) > 1e-6) ++renormalised;
    keep.push_back(i);
  }
  if (renormalised)
    events.push_back({0.0, 0, "attitude: " + std::to_string(renormalised) +
                                  " quaternion(s) not of unit norm (by more than 1e-6), normalised",
                      true, ReplayEventKind::NotUnit, renormalised});
  Eigen::Quaterniond previous_raw = Eigen::Quaterniond::Identity();
  bool have_raw = false;
  out.t_s.reserve(keep.size());
  out.q_body_from_eci.reserve(keep.size());
  out.line.reserve(keep.size());
  for (size_t i : sortedIndices(tm, std::move(keep), "attitude", events)) {
    const TelemetrySample& s = tm.samples[i];
    Eigen::Quaterniond q = s.q_body_from_eci.normalized();
    if (!out.t_s.empty() && s.t_s - out.t_s.back() < 1e-9) {
      const double angle = q.angularDistance(out.q_body_from_eci.back());
      events.push_back({s.t_s, s.line,
                        angle < 1e-9 ? "attitude: duplicate time, repeated sample dropped"
                                     : fmt("attitude: duplicate time with a different attitude "
                                           "(%.3f arcsec away), the first sample kept (line %.0f)",
                                           angle * 206264.80624709636, out.line.back()),
                        false, angle < 1e-9 ? ReplayEventKind::Duplicate : ReplayEventKind::Conflict});
      continue;
    }
    // A flip is a pair of neighbouring samples AS WRITTEN with q.q' < 0 (counted against the
    // previous raw sample); continuity is made against the previous sample as kept.
    if (have_raw && q.coeffs().dot(previous_raw.coeffs()) < 0.0) ++flips;
    previous_raw = q;
    have_raw = true;
    if (!out.q_body_from_eci.empty() && q.coeffs().dot(out.q_body_from_eci.back().coeffs()) < 0.0)
      q.coeffs() = -q.coeffs();
    out.t_s.push_back(s.t_s);
    out.q_body_from_eci.push_back(q);
    out.line.push_back(s.line);
  }
  if (flips)
    events.push_back({0.0, 0, "attitude: " + std::to_string(flips) +
                                  " quaternion sign flip(s) (q and -q are one attitude): made continuous",
                      true, ReplayEventKind::SignFlips, flips});
  return out;
}

}  // namespace vizir
