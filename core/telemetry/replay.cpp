#include "core/telemetry/replay.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <functional>
#include <limits>
#include <thread>
#include <type_traits>
#include <utility>

#include "core/earth/constants.hpp"
#include "core/earth/moon.hpp"
#include "core/earth/sun.hpp"
#include "core/frames/earth_rotation.hpp"
#include "core/frames/orbital_frame.hpp"
#include "core/math/mrp.hpp"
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
  // Progress: a sample smoothed and interpolated is one unit of work, either block. With two
  // threads the attitudes' count comes from theirs (att_done) and is reported from this one.
  const double total = double(pos.t_s.size() + att.t_s.size()) + 1.0;
  std::atomic<size_t> att_done{0};
  std::atomic<bool> stop{false};  // the positions failed: the attitudes' thread gives up
  const bool parallel = o.threads != 1 && !pos.t_s.empty() && !att.t_s.empty();
  auto report = [&o, total, &att_done](const char* stage, size_t pos_done) {
    o.progress(0.05 + 0.95 * double(pos_done + att_done.load()) / total, stage);
  };
  rp.has_pos_ = !pos.t_s.empty();
  rp.has_att_ = !att.t_s.empty();
  if (!rp.has_pos_ && !rp.has_att_) throw InputError(tm.source + ": no usable telemetry samples");
  GravityJ2 gravity{kEarthMu_m3_s2, kEarthJ2, kEarthJ2Radius_m, Eigen::Vector3d::UnitZ()};
  if (o.pole_eci) gravity.pole = *o.pole_eci;
  else if (tm.epoch_utc) gravity.pole = earthPoleEci(MissionClock(*tm.epoch_utc).tt(0.0));

  // Each block's runs, events and span. Every run is smoothed first (positions in place), then
  // the runs' interpolants are made: a block that is one run moves its series into them (no
  // copy), others take slices and release the series after. The memory of a long file is the
  // series or the interpolants, not both.
  auto slice = [](const auto& v, size_t b, size_t e) {
    return std::decay_t<decltype(v)>(v.begin() + static_cast<std::ptrdiff_t>(b), v.begin() + static_cast<std::ptrdiff_t>(e));
  };
  auto positions = [&](std::vector<ReplayEvent>& events) {
    ReplayBlockSummary& s = rp.pos_summary_;
    s.samples = pos.t_s.size();
    s.period_s = medianStep(pos.t_s);
    s.max_gap_s = o.max_gap_s.value_or(3.0 * s.period_s);
    const size_t before = events.size();
    const std::function<void(size_t)> progress = [&](size_t done) { report("positions", done); };
    const std::vector<std::pair<size_t, size_t>> rs = runs(pos.t_s, s.max_gap_s, "position", events);
    std::vector<char> smoothed;
    for (auto [b, e] : rs) {
      smoothed.push_back(o.smooth && smoothPositions(pos, b, e, o.smoothing, events, progress));
      s.smoothed |= smoothed.back() != 0;
      report("positions", e);
    }
    for (size_t i = before; i < events.size(); ++i)
      s.outliers += events[i].kind == ReplayEventKind::Outlier ? 1 : 0;
    const std::pair<double, double> span(pos.t_s.front(), pos.t_s.back());
    std::vector<int>().swap(pos.line);  // no longer needed
    for (size_t k = 0; k < rs.size(); ++k) {
      const auto [b, e] = rs[k];
      const bool whole = b == 0 && e == pos.t_s.size();
      std::vector<double> t = whole ? std::move(pos.t_s) : slice(pos.t_s, b, e);
      std::vector<StateRvEci> x = whole ? std::move(pos.x) : slice(pos.x, b, e);
      PositionRun run;
      run.t0 = t.front();
      run.t1 = t.back();
      // The Sun and Moon are given where a position is: a table over a run sampled at least as
      // densely as its nodes (never more nodes than samples, whatever the span).
      if (o.sky_table && rp.clock_ && run.t1 - run.t0 <= SkyTable::kMinNodeStep_s * double(t.size() - 1))
        run.sky = SkyTable(*rp.clock_, run.t0, run.t1);
      if (pos.velocity) {
        run.blend = OrbitBlend(std::move(t), std::move(x), gravity);
      } else {
        std::vector<Eigen::Vector3d> r;
        r.reserve(x.size());
        for (const StateRvEci& xi : x) r.push_back(xi.r_m);
        // Clamped ends: the smoothing's derivative, else one-sided differences.
        const Eigen::Vector3d d0 = smoothed[k] ? x.front().v_m_s : endSlope(t, r, true);
        const Eigen::Vector3d dn = smoothed[k] ? x.back().v_m_s : endSlope(t, r, false);
        std::vector<StateRvEci>().swap(x);
        run.spline = CubicSpline3(std::move(t), std::move(r), d0, dn);
      }
      rp.pos_runs_.push_back(std::move(run));
    }
    pos = PositionSeries();  // no longer needed
    s.runs = rp.pos_runs_.size();
    return span;
  };
  // The attitudes' progress: `done` samples so far; throws Cancelled as o.progress would.
  auto attitudes = [&](std::vector<ReplayEvent>& events, const std::function<void(size_t)>& progress) {
    ReplayBlockSummary& s = rp.att_summary_;
    s.samples = att.t_s.size();
    s.period_s = medianStep(att.t_s);
    s.max_gap_s = o.max_gap_s.value_or(3.0 * s.period_s);
    const size_t before = events.size();
    const std::vector<std::pair<size_t, size_t>> rs = runs(att.t_s, s.max_gap_s, "attitude", events);
    std::vector<SmoothedAttitudes> sm;
    for (auto [b, e] : rs) {
      sm.push_back(o.smooth ? smoothAttitudes(att, b, e, o.smoothing, events, progress) : rawAttitudes(att, b, e));
      s.smoothed |= sm.back().smoothed;
      progress(e);
    }
    for (size_t i = before; i < events.size(); ++i)
      s.outliers += events[i].kind == ReplayEventKind::Outlier ? 1 : 0;
    const std::pair<double, double> span(att.t_s.front(), att.t_s.back());
    std::vector<double> t_s = std::move(att.t_s);
    att = AttitudeSeries();  // no longer needed but for the times
    for (size_t k = 0; k < rs.size(); ++k) {
      const auto [b, e] = rs[k];
      const bool whole = b == 0 && e == t_s.size();
      AttitudeRun run;
      run.t0 = t_s[b];
      run.t1 = t_s[e - 1];
      std::vector<double> part;  // the run's times when it is not the whole block
      if (!whole) part = slice(t_s, b, e);
      run.spline = AttitudeSpline(whole ? t_s : part, sm[k].x, sm[k].smoothed);
      rp.att_runs_.push_back(std::move(run));
      sm[k] = SmoothedAttitudes();
    }
    s.runs = rp.att_runs_.size();
    return span;
  };

  // Both blocks at once on two threads (they share nothing until their events are merged, in
  // the order one thread makes them: the same replay), else one after the other.
  std::vector<ReplayEvent> att_events;
  std::pair<double, double> att_span;
  std::exception_ptr att_error;
  std::thread att_thread;
  if (parallel)
    att_thread = std::thread([&] {
      try {
        att_span = attitudes(att_events, [&](size_t done) {
          if (stop.load() || (o.progress.cancel && o.progress.cancel->load())) throw Cancelled();
          att_done.store(done);
        });
      } catch (...) {
        att_error = std::current_exception();
      }
    });
  rp.t0_ = std::numeric_limits<double>::infinity();
  rp.t1_ = -rp.t0_;
  auto widen = [&rp](const std::pair<double, double>& span) {
    rp.t0_ = std::min(rp.t0_, span.first);
    rp.t1_ = std::max(rp.t1_, span.second);
  };
  if (rp.has_pos_) {
    try {
      widen(positions(rp.events_));
    } catch (...) {
      stop.store(true);
      if (att_thread.joinable()) att_thread.join();
      throw;
    }
  }
  const size_t pos_done = rp.pos_summary_.samples;
  if (parallel) {
    att_thread.join();
    if (att_error) std::rethrow_exception(att_error);
    rp.events_.insert(rp.events_.end(), std::make_move_iterator(att_events.begin()),
                      std::make_move_iterator(att_events.end()));
    widen(att_span);
    report("attitudes", pos_done);
  } else if (rp.has_att_) {
    widen(attitudes(rp.events_, [&](size_t done) { report("attitudes", pos_done + done); }));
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
