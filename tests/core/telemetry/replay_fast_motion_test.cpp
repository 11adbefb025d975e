// Smoothing through the demo plan's slews and routes (the repro of
// `vizir-cli synth-telemetry demo.json --noise-attitude-arcsec 60 --gaps 600:610` then
// `replay`): the smoothed attitude is nowhere worse than the raw samples by more than the noise,
// clearly better on every stretch, no real sample is rejected; an injected outlier is rejected
// and does not leak; noise-free telemetry reports no outliers. The figures are printed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "core/earth/constants.hpp"
#include "core/mission/mission_json.hpp"
#include "core/simulation/plan_reference.hpp"
#include "core/telemetry/replay.hpp"
#include "core/telemetry/synthesizer.hpp"

namespace vizir {
namespace {

constexpr double kArcsec = kPi / (180.0 * 3600.0);

struct Demo {
  Mission mission = loadMission(std::string(VIZIR_SOURCE_DIR) + "/tests/data/valid/demo.json");
  std::shared_ptr<const GuidancePlan> plan = GuidancePlan::compute(mission);
  Eigen::Quaterniond mount = cameraFromBody(mission.camera);

  /// The truth of vizir-cli synth-telemetry: the orbit and the plan's body attitude.
  TruthSample operator()(double t) const {
    TruthSample x;
    const StateEci s = plan->environment().ephemeris().stateAt(t);
    x.r_v_eci = std::make_pair(s.r_m, s.v_m_s);
    for (const RouteGuidance& r : plan->routes())
      if (t >= r.t0_s && t <= r.t1_s) x.q_body_from_eci = mount.conjugate() * plan->sample(r, t).q_cam_from_eci;
    return x;
  }
};

const Demo& demo() {
  static const Demo d;
  return d;
}

/// The CLI's defaults (seed 1, 5 m, 0.05 m/s) with the given attitude noise and gaps.
Telemetry synth(double noise_arcsec, std::vector<std::pair<double, double>> gaps, bool noise_free = false) {
  const Demo& d = demo();
  SynthOptions o;
  o.t0_s = d.plan->routes().front().t0_s;
  o.t1_s = d.plan->routes().back().t1_s;
  o.noise_attitude_arcsec = noise_arcsec;
  if (noise_free) o.noise_position_m = o.noise_velocity_m_s = 0.0;
  o.gaps_s = std::move(gaps);
  return synthesizeTelemetry(std::cref(d), o, std::nullopt);
}

size_t countEvents(const TelemetryReplay& rp, const std::string& what) {
  size_t n = 0;
  for (const ReplayEvent& ev : rp.events()) n += ev.message.find(what) != std::string::npos;
  return n;
}

/// Errors against the truth at the samples' times: per sample and RMS per plan stretch.
struct StretchErrors {
  std::string name;
  double att_raw = 0, att_smooth = 0, pos_raw = 0, pos_smooth = 0;  ///< RMS, arcsec and m
  double att_smooth_max = 0, att_excess_max = 0;  ///< max smoothed error, max (smoothed - raw)
  double pos_smooth_max = 0;
};

std::vector<StretchErrors> stretchErrors(const Telemetry& tm, const TelemetryReplay& smooth,
                                         const TelemetryReplay& raw) {
  const Demo& d = demo();
  std::vector<StretchErrors> out;
  for (const RouteGuidance& r : d.plan->routes()) {
    StretchErrors e;
    e.name = r.route_index < 0 ? "slew" : "route " + std::to_string(r.route_index);
    int n = 0;
    for (const TelemetrySample& s : tm.samples) {
      const bool last = &r == &d.plan->routes().back();
      if (s.t_s < r.t0_s || (last ? s.t_s > r.t1_s : s.t_s >= r.t1_s)) continue;
      const TruthSample x = d(s.t_s);
      const ReplaySample a = smooth.at(s.t_s), b = raw.at(s.t_s);
      const double da = a.attitude.q_body_from_eci.angularDistance(*x.q_body_from_eci) / kArcsec;
      const double db = b.attitude.q_body_from_eci.angularDistance(*x.q_body_from_eci) / kArcsec;
      const double pa = (a.eci.r_m - x.r_v_eci->first).norm(), pb = (b.eci.r_m - x.r_v_eci->first).norm();
      e.att_smooth += da * da, e.att_raw += db * db, e.pos_smooth += pa * pa, e.pos_raw += pb * pb;
      e.att_smooth_max = std::max(e.att_smooth_max, da);
      e.att_excess_max = std::max(e.att_excess_max, da - db);
      e.pos_smooth_max = std::max(e.pos_smooth_max, pa);
      ++n;
    }
    for (double* v : {&e.att_raw, &e.att_smooth, &e.pos_raw, &e.pos_smooth}) *v = std::sqrt(*v / n);
    out.push_back(e);
  }
  return out;
}

TelemetryReplay rawReplay(const Telemetry& tm) {
  ReplayOptions o;
  o.smooth = false;
  return TelemetryReplay::build(tm, o);
}

TEST(ReplayFastMotion, SmoothingIsNeverWorseThanRawThroughSlewsAndRoutes) {
  const double noise = 60.0, noise_3d = noise * std::sqrt(3.0);  // per axis; total ~104 arcsec
  const Telemetry tm = synth(noise, {{600.0, 610.0}});
  const TelemetryReplay rp = TelemetryReplay::build(tm), raw = rawReplay(tm);
  EXPECT_TRUE(rp.attitudeSummary().smoothed);
  EXPECT_EQ(rp.attitudeSummary().outliers, 0u);  // none injected: no real sample rejected
  EXPECT_EQ(rp.positionSummary().outliers, 0u);
  EXPECT_EQ(countEvents(rp, "outlier"), 0u);
  const std::vector<StretchErrors> es = stretchErrors(tm, rp, raw);
  ASSERT_EQ(es.size(), 5u);  // route 0, slew, route 1, slew, route 2
  for (const StretchErrors& e : es) {
    std::printf("[ figures ] demo, 60 arcsec / 5 m noise, %-7s: attitude RMS %.1f raw -> %.1f arcsec smoothed "
                "(max %.1f, max excess over raw %.1f); position RMS %.2f -> %.2f m (max %.2f)\n",
                e.name.c_str(), e.att_raw, e.att_smooth, e.att_smooth_max, e.att_excess_max, e.pos_raw,
                e.pos_smooth, e.pos_smooth_max);
    EXPECT_LT(e.att_smooth, 0.55 * e.att_raw) << e.name;        // measured 0.32 .. 0.43
    EXPECT_LT(e.att_excess_max, noise_3d) << e.name;            // measured <= 40 arcsec
    EXPECT_LT(e.att_smooth_max, 1.5 * noise_3d) << e.name;      // measured <= 118 (run ends)
    EXPECT_LT(e.pos_smooth, 0.5 * e.pos_raw) << e.name;         // measured 0.06 .. 0.31
  }
}

TEST(ReplayFastMotion, InjectedOutliersAreRejectedAndDoNotLeak) {
  const double noise = 60.0, noise_3d = noise * std::sqrt(3.0);
  const Telemetry clean_tm = synth(noise, {{600.0, 610.0}});
  Telemetry tm = clean_tm;
  const double t_bad[] = {650.0, 728.0};  // mid-slew; route 1's start, where the fits failed
  for (TelemetrySample& s : tm.samples)
    for (double t : t_bad)
      if (s.t_s == t)
        s.q_body_from_eci = Eigen::Quaterniond(Eigen::AngleAxisd(3000.0 * kArcsec, Eigen::Vector3d(1, 2, 3).normalized())) *
                            s.q_body_from_eci;
  for (TelemetrySample& s : tm.samples)
    if (s.t_s == t_bad[1]) s.r_eci_m += Eigen::Vector3d(2000.0, -1000.0, 500.0);  // a 2.3 km GNSS jump
  const TelemetryReplay rp = TelemetryReplay::build(tm), clean = TelemetryReplay::build(clean_tm);
  EXPECT_EQ(rp.attitudeSummary().outliers, 2u);
  EXPECT_EQ(rp.positionSummary().outliers, 1u);
  for (const ReplayEvent& ev : rp.events()) {
    if (ev.kind == ReplayEventKind::Outlier) {
      EXPECT_TRUE(ev.t_s == t_bad[0] || ev.t_s == t_bad[1]) << ev.t_s << ": " << ev.message;
    }
  }
  double leak = 0.0, worst = 0.0, pos_leak = 0.0;
  for (double t0 : t_bad)
    for (double t = t0 - 10.0; t <= t0 + 10.0; t += 0.5) {
      const ReplaySample a = rp.at(t), c = clean.at(t);
      leak = std::max(leak, a.attitude.q_body_from_eci.angularDistance(c.attitude.q_body_from_eci) / kArcsec);
      worst = std::max(worst, a.attitude.q_body_from_eci.angularDistance(*demo()(t).q_body_from_eci) / kArcsec);
      pos_leak = std::max(pos_leak, (a.eci.r_m - c.eci.r_m).norm());
    }
  std::printf("[ figures ] demo, two 3000 arcsec outliers and a 2.3 km one: within 10 s, %.1f arcsec from the "
              "clean replay (max error %.1f arcsec), %.2f m\n", leak, worst, pos_leak);
  EXPECT_LT(leak, 0.5 * noise_3d);  // vs the 3000 arcsec jumps; measured 16
  EXPECT_LT(worst, 1.5 * noise_3d);  // measured 65
  EXPECT_LT(pos_leak, 5.0);          // vs 2300 m
}

TEST(ReplayFastMotion, NoiseFreeTelemetryReportsNoOutliers) {
  const Telemetry tm = synth(0.0, {}, true);
  const TelemetryReplay rp = TelemetryReplay::build(tm), raw = rawReplay(tm);
  EXPECT_EQ(rp.attitudeSummary().outliers, 0u);
  EXPECT_EQ(rp.positionSummary().outliers, 0u);
  EXPECT_EQ(countEvents(rp, "outlier"), 0u);
  double att = 0.0, pos = 0.0;
  for (const StretchErrors& e : stretchErrors(tm, rp, raw))
    att = std::max(att, e.att_smooth_max), pos = std::max(pos, e.pos_smooth_max);
  std::printf("[ figures ] demo, noise-free: smoothed max error %.3g arcsec, %.3g m\n", att, pos);
  EXPECT_LT(att, 0.1);   // the noise floor, 0.08 arcsec per axis
  EXPECT_LT(pos, 0.01);  // floor 1 mm per axis
}

}  // namespace
}  // namespace vizir
