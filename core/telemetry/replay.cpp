#include "core/telemetry/replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/earth/constants.hpp"
#include "core/earth/moon.hpp"
#include "core/earth/sun.hpp"
#include "core/frames/orbital_frame.hpp"
#include "core/math/mrp.hpp"
#include "core/orbit/make_ephemeris.hpp"
#include "core/telemetry/attitude_frame.hpp"
#include "core/time/time_scales.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

double medianStep(const std::vector<double>& t) {
  if (t.size() < 2) return 0.0;
  std::vector<double> d(t.size() - 1);
  for (size_t i = 1; i < t.size(); ++i) d[i - 1] = t[i] - t[i - 1];
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

/// Runs [b, e) separated by steps longer than max_gap; gaps and lone samples reported.
std::vector<std::pair<size_t, size_t>> runs(const std::vector<double>& t, double max_gap,
                                            const char* block, std::vector<ReplayEvent>& events) {
  std::vector<std::pair<size_t, size_t>> out;
  size_t b = 0;
  for (size_t i = 1; i <= t.size(); ++i) {
    if (i < t.size() && t[i] - t[i - 1] <= max_gap) continue;
    if (i < t.size()) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s: gap of %.6g s (to t = %.6g s), longer than %.6g s: left empty",
                    block, t[i] - t[i - 1], t[i], max_gap);
      events.push_back({t[i - 1], 0, buf, false, ReplayEventKind::Gap});
    }
    if (i - b >= 2) out.emplace_back(b, i);
    else
      events.push_back({t[b], 0, std::string(block) + ": a lone sample between gaps, not replayed", false,
                        ReplayEventKind::LoneSample});
    b = i;
  }
  return out;
}

template <class Run>
const Run* findRun(const std::vector<Run>& rs, double t) {
  auto it = std::lower_bound(rs.begin(), rs.end(), t, [](const Run& r, double x) { return r.t1 < x; });
  if (it == rs.end() || t < it->t0) return nullptr;
  return &*it;
}

}  // namespace

TelemetryReplay TelemetryReplay::build(const Telemetry& tm, const ReplayOptions& o) {
  return build(tm, nullptr, o);
}

TelemetryReplay TelemetryReplay::build(Telemetry&& tm, const ReplayOptions& o) {
  return build(tm, &tm.samples, o);
}

TelemetryReplay TelemetryReplay::build(const Telemetry& tm, std::vector<TelemetrySample>* release,
                                       const ReplayOptions& o) {
  requireBodyAttitude(tm);  // a camera attitude must have gone through the mount (attitude_frame.hpp)
  TelemetryReplay rp;
  rp.epoch_utc_ = tm.epoch_utc;
  if (rp.epoch_utc_) rp.clock_.emplace(*rp.epoch_utc_);
  o.progress(0.0, "cleaning");
  PositionSeries pos = cleanPositions(tm, rp.events_);
  AttitudeSeries att = cleanAttitudes(tm, rp.events_);
  if (release) std::vector<TelemetrySample>().swap(*release);
  // Progress: a sample smoothed and interpolated is one unit of work, either block.
  const double total = double(pos.t_s.size() + att.t_s.size()) + 1.0;
  auto step = [&](const char* stage, size_t done_before) {
    return [&o, stage, done_before, total](size_t done) {
      o.progress(0.05 + 0.95 * double(done_before + done) / total, stage);
    };
  };
  rp.has_pos_ = !pos.t_s.empty();
  rp.has_att_ = !att.t_s.empty();
  if (!rp.has_pos_ && !rp.has_att_) throw InputError(tm.source + ": no usable telemetry samples");
  GravityJ2 gravity{kEarthMu_m3_s2, kEarthJ2, kEarthJ2Radius_m, Eigen::Vector3d::UnitZ()};
  if (o.pole_eci) gravity.pole = *o.pole_eci;
  else if (tm.epoch_utc) gravity.pole = earthPoleEci(MissionClock(*tm.epoch_utc).tt(0.0));
  rp.t0_ = std::numeric_limits<double>::infinity();
  rp.t1_ = -rp.t0_;

  if (rp.has_pos_) {
    ReplayBlockSummary& s = rp.pos_summary_;
    s.samples = pos.t_s.size();
    s.period_s = medianStep(pos.t_s);
    s.max_gap_s = o.max_gap_s.value_or(3.0 * s.period_s);
    const size_t before = rp.events_.size();
    for (auto [b, e] : runs(pos.t_s, s.max_gap_s, "position", rp.events_)) {
      const std::vector<double> t(pos.t_s.begin() + static_cast<std::ptrdiff_t>(b),
                                  pos.t_s.begin() + static_cast<std::ptrdiff_t>(e));
      SmoothedPositions sm;
      if (o.smooth) sm = smoothPositions(pos, b, e, o.smoothing, rp.events_, step("positions", 0));
      else sm.x.assign(pos.x.begin() + static_cast<std::ptrdiff_t>(b), pos.x.begin() + static_cast<std::ptrdiff_t>(e));
      s.smoothed |= sm.smoothed;
      PositionRun run;
      run.t0 = t.front();
      run.t1 = t.back();
      // The Sun and Moon are given where a position is: a table over a run sampled at least as
      // densely as its nodes (never more nodes than samples, whatever the span).
      if (o.sky_table && rp.clock_ && run.t1 - run.t0 <= SkyTable::kMinNodeStep_s * double(e - b - 1))
        run.sky = SkyTable(*rp.clock_, run.t0, run.t1);
      if (pos.velocity) {
        run.blend = OrbitBlend(t, sm.x, gravity);
      } else {
        std::vector<Eigen::Vector3d> r;
        for (const StateEci& x : sm.x) r.push_back(x.r_m);
        // Clamped ends: the smoothing's derivative, else one-sided differences.
        const Eigen::Vector3d d0 = sm.smoothed ? sm.x.front().v_m_s : endSlope(t, r, true);
        const Eigen::Vector3d dn = sm.smoothed ? sm.x.back().v_m_s : endSlope(t, r, false);
        run.spline = CubicSpline3(t, r, d0, dn);
      }
      rp.pos_runs_.push_back(std::move(run));
      o.progress(0.05 + 0.95 * double(e) / total, "positions");
    }
    for (size_t i = before; i < rp.events_.size(); ++i)
      s.outliers += rp.events_[i].kind == ReplayEventKind::Outlier ? 1 : 0;
    s.runs = rp.pos_runs_.size();
    rp.t0_ = std::min(rp.t0_, pos.t_s.front());
    rp.t1_ = std::max(rp.t1_, pos.t_s.back());
  }
  const size_t pos_done = pos.t_s.size();
  pos = PositionSeries();  // no longer needed: its memory for the attitudes
  if (rp.has_att_) {
    ReplayBlockSummary& s = rp.att_summary_;
    s.samples = att.t_s.size();
    s.period_s = medianStep(att.t_s);
    s.max_gap_s = o.max_gap_s.value_or(3.0 * s.period_s);
    const size_t before = rp.events_.size();
    for (auto [b, e] : runs(att.t_s, s.max_gap_s, "attitude", rp.events_)) {
      const std::vector<double> t(att.t_s.begin() + static_cast<std::ptrdiff_t>(b),
                                  att.t_s.begin() + static_cast<std::ptrdiff_t>(e));
      const SmoothedAttitudes sm = o.smooth ? smoothAttitudes(att, b, e, o.smoothing, rp.events_,
                                                              step("attitudes", pos_done))
                                            : rawAttitudes(att, b, e);
      s.smoothed |= sm.smoothed;
      AttitudeRun run;
      run.t0 = t.front();
      run.t1 = t.back();
      run.spline = AttitudeSpline(t, sm.x, sm.smoothed);
      rp.att_runs_.push_back(std::move(run));
      o.progress(0.05 + 0.95 * double(pos_done + e) / total, "attitudes");
    }
    for (size_t i = before; i < rp.events_.size(); ++i)
      s.outliers += rp.events_[i].kind == ReplayEventKind::Outlier ? 1 : 0;
    s.runs = rp.att_runs_.size();
    rp.t0_ = std::min(rp.t0_, att.t_s.front());
    rp.t1_ = std::max(rp.t1_, att.t_s.back());
  }
  std::stable_sort(rp.events_.begin(), rp.events_.end(),
                   [](const ReplayEvent& a, const ReplayEvent& b) {
                     if (a.whole_series != b.whole_series) return a.whole_series;  // summaries first
                     return a.t_s < b.t_s;
                   });
  return rp;
}

ReplaySample TelemetryReplay::at(double t_s) const {
  ReplaySample out;
  out.t_s = t_s;
  const PositionRun* pos_run = nullptr;
  if (has_pos_) {
    if (const PositionRun* r = pos_run = findRun(pos_runs_, t_s)) {
      out.has_position = true;
      if (!r->blend.empty()) {
        out.eci = r->blend.at(t_s);
      } else {
        const Hermite3d h = r->spline.at(t_s);
        out.eci = StateEci{h.p, h.dp, h.ddp};
      }
    } else {
      out.gap = true;
    }
  }
  if (has_att_) {
    if (const AttitudeRun* r = findRun(att_runs_, t_s)) {
      out.has_attitude = true;
      out.attitude = r->spline.at(t_s);
    } else {
      out.gap = true;
    }
  }
  if (out.has_position && out.eci.r_m.cross(out.eci.v_m_s).norm() > 0.0) {
    out.has_orbital_frame = true;
    out.q_orbital_from_eci = q_orbital_from_frame_triad(out.eci.r_m, out.eci.v_m_s);
  }
  if (clock_ && out.has_orbital_frame) {
    out.has_sky = true;
    if (pos_run->sky.covers(t_s)) {
      out.sun_eci = pos_run->sky.sunDirectionEci(t_s);
      out.moon_eci = (pos_run->sky.moonPositionEci_m(t_s) - out.eci.r_m).normalized();
    } else {
      const JulianDate2 tt = clock_->tt(t_s);
      out.sun_eci = sunDirectionEci(tt);
      out.moon_eci = moonDirectionFrom(out.eci.r_m, tt);
    }
    out.sun_orbital = out.q_orbital_from_eci * out.sun_eci;
    out.moon_orbital = out.q_orbital_from_eci * out.moon_eci;
  }
  return out;
}

}  // namespace vizir
