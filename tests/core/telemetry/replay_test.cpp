// Replay on synthetic telemetry with a known truth (Kepler orbit, Earth-pointing attitude with a
// roll oscillation): smoothing reduces noise, outliers are rejected without leaking, gaps stay
// gaps, sign flips, duplicates and disorder change nothing; interpolation errors; orbit-aware
// replay of hourly ISS samples. The measured figures are printed (README "Telemetry replay").
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <cstdio>

#include "tests/core/telemetry/telemetry_test_support.hpp"
#include "core/earth/constants.hpp"
#include "core/earth/moon.hpp"
#include "core/earth/sun.hpp"
#include "core/frames/orbital_frame.hpp"
#include "core/orbit/kepler_ephemeris.hpp"
#include "core/orbit/keplerian_elements.hpp"
#include "core/telemetry/oem.hpp"
#include "core/telemetry/replay.hpp"
#include "core/telemetry/synthesizer.hpp"

namespace vizir {
namespace {

constexpr double kArcsec = kPi / (180.0 * 3600.0);

struct Truth {
  KeplerEphemeris orbit{stateFromElements(KeplerianElements{6978137.0, 0.001, 97.8 * kDegToRad, 1.0, 0.5, 0.2}, kEarthMu_m3_s2), 0.0, kEarthMu_m3_s2};
  StateEci state(double t) const { return orbit.stateAt(t); }
  Eigen::Quaterniond q(double t) const {
    const StateEci s = state(t);
    const Eigen::Quaterniond q_orb(R_orbital_from_frame(s.r_m, s.v_m_s));
    return Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * std::sin(0.02 * t), Eigen::Vector3d::UnitX())) * q_orb;
  }
  TruthSample operator()(double t) const {
    const StateEci s = state(t);
    return TruthSample{std::make_pair(s.r_m, s.v_m_s), q(t)};
  }
};

Telemetry synth(double period, double noise_m, double noise_arcsec, unsigned seed = 7,
                bool flips = false, std::vector<std::pair<double, double>> gaps = {}) {
  SynthOptions o;
  o.t0_s = 0.0;
  o.t1_s = 1200.0;
  o.period_s = period;
  o.noise_position_m = noise_m;
  o.noise_velocity_m_s = noise_m / 100.0;
  o.noise_attitude_arcsec = noise_arcsec;
  o.seed = seed;
  o.random_sign_flips = flips;
  o.gaps_s = std::move(gaps);
  return synthesizeTelemetry(Truth{}, o, std::nullopt);
}

struct Errors {
  double pos_rms_m = 0, att_rms_arcsec = 0, pos_max_m = 0, att_max_arcsec = 0;
};

Errors errors(const TelemetryReplay& rp, double t0, double t1, double step) {
  const Truth truth;
  Errors e;
  int n = 0;
  for (double t = t0; t <= t1; t += step, ++n) {
    const ReplaySample s = rp.at(t);
    const double dp = (s.eci.r_m - truth.state(t).r_m).norm();
    const double da = s.attitude.q_body_from_eci.angularDistance(truth.q(t)) / kArcsec;
    e.pos_rms_m += dp * dp;
    e.att_rms_arcsec += da * da;
    e.pos_max_m = std::max(e.pos_max_m, dp);
    e.att_max_arcsec = std::max(e.att_max_arcsec, da);
  }
  e.pos_rms_m = std::sqrt(e.pos_rms_m / n);
  e.att_rms_arcsec = std::sqrt(e.att_rms_arcsec / n);
  return e;
}

TEST(TelemetryReplay, SmoothingReducesNoiseNotJustInterpolates) {
  const Telemetry tm = synth(1.0, 5.0, 10.0);
  ReplayOptions raw;
  raw.smooth = false;
  const Errors e_raw = errors(TelemetryReplay::build(tm, raw), 0.0, 1200.0, 0.5);
  const TelemetryReplay rp = TelemetryReplay::build(tm);
  const Errors e = errors(rp, 0.0, 1200.0, 0.5);
  std::printf("[ figures ] 1 Hz, 5 m / 10 arcsec noise: position RMS %.3f m raw -> %.3f m smoothed (x%.1f), "
              "attitude RMS %.3f -> %.3f arcsec (x%.1f)\n",
              e_raw.pos_rms_m, e.pos_rms_m, e_raw.pos_rms_m / e.pos_rms_m, e_raw.att_rms_arcsec,
              e.att_rms_arcsec, e_raw.att_rms_arcsec / e.att_rms_arcsec);
  EXPECT_TRUE(rp.positionSummary().smoothed);
  EXPECT_TRUE(rp.attitudeSummary().smoothed);
  EXPECT_GT(e_raw.pos_rms_m / e.pos_rms_m, 4.0);
  EXPECT_GT(e_raw.att_rms_arcsec / e.att_rms_arcsec, 2.5);
  EXPECT_EQ(rp.positionSummary().outliers + rp.attitudeSummary().outliers, 0u);  // none injected
}

TEST(TelemetryReplay, OutlierIsRejectedReportedAndDoesNotLeak) {
  Telemetry tm = synth(1.0, 5.0, 10.0);
  tm.samples[600].r_eci_m += Eigen::Vector3d(2000.0, -1000.0, 500.0);  // a 2.3 km GNSS jump
  tm.samples[300].q_body_from_eci =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * kDegToRad, Eigen::Vector3d::UnitY())) * tm.samples[300].q_body_from_eci;
  const TelemetryReplay rp = TelemetryReplay::build(tm);
  int pos = 0, att = 0;
  for (const ReplayEvent& ev : rp.events()) {
    if (ev.kind == ReplayEventKind::Outlier && ev.t_s == 600.0) ++pos;
    if (ev.kind == ReplayEventKind::Outlier && ev.t_s == 300.0) ++att;
  }
  EXPECT_EQ(pos, 1);
  EXPECT_EQ(att, 1);
  EXPECT_EQ(rp.positionSummary().outliers, 1u);
  EXPECT_EQ(rp.attitudeSummary().outliers, 1u);
  const Errors clean = errors(TelemetryReplay::build(synth(1.0, 5.0, 10.0)), 0.0, 1200.0, 0.5);
  const Errors near_pos = errors(rp, 590.0, 610.0, 0.5), near_att = errors(rp, 290.0, 310.0, 0.5);
  std::printf("[ figures ] around the outliers: position max %.3f m, attitude max %.3f arcsec (clean RMS %.3f m, %.3f arcsec)\n",
              near_pos.pos_max_m, near_att.att_max_arcsec, clean.pos_rms_m, clean.att_rms_arcsec);
  EXPECT_LT(near_pos.pos_max_m, 5.0);        // vs the 2.3 km jump
  EXPECT_LT(near_att.att_max_arcsec, 15.0);  // vs the 1800 arcsec jump
}

TEST(TelemetryReplay, GapStaysAGap) {
  const Telemetry tm = synth(1.0, 5.0, 10.0, 7, false, {{400.0, 460.0}});
  const TelemetryReplay rp = TelemetryReplay::build(tm);
  for (double t : {399.5, 420.0, 459.5}) {
    const ReplaySample s = rp.at(t);
    EXPECT_TRUE(s.gap) << t;
    EXPECT_FALSE(s.has_position || s.has_attitude) << t;
  }
  EXPECT_TRUE(rp.at(399.0).has_position && !rp.at(399.0).gap);
  EXPECT_TRUE(rp.at(460.0).has_attitude);
  EXPECT_EQ(rp.positionSummary().runs, 2u);
  ReplayOptions wide;
  wide.max_gap_s = 100.0;  // --max-gap-s 100: the 61 s gap is bridged
  EXPECT_FALSE(TelemetryReplay::build(tm, wide).at(420.0).gap);
}

TEST(TelemetryReplay, TwoThreadsBuildTheSameReplayAsOne) {
  // Outliers, a gap and sign flips, so that both blocks report events of their own.
  Telemetry tm = synth(1.0, 5.0, 10.0, 11, true, {{400.0, 460.0}});
  tm.samples[600].r_eci_m += Eigen::Vector3d(2000.0, -1000.0, 500.0);
  tm.samples[300].q_body_from_eci =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * kDegToRad, Eigen::Vector3d::UnitY())) * tm.samples[300].q_body_from_eci;
  ReplayOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const TelemetryReplay a = TelemetryReplay::build(tm, one), b = TelemetryReplay::build(tm, two);
  ASSERT_EQ(a.events().size(), b.events().size());
  EXPECT_GE(a.events().size(), 4u);
  for (size_t i = 0; i < a.events().size(); ++i) {
    EXPECT_EQ(a.events()[i].message, b.events()[i].message);
    EXPECT_EQ(a.events()[i].t_s, b.events()[i].t_s);
  }
  EXPECT_EQ(a.positionSummary().outliers, b.positionSummary().outliers);
  EXPECT_EQ(a.attitudeSummary().runs, b.attitudeSummary().runs);
  EXPECT_EQ(a.t0_s(), b.t0_s());
  EXPECT_EQ(a.t1_s(), b.t1_s());
  for (double t = 0.0; t <= 1200.0; t += 0.25) {  // the same bits
    const ReplaySample x = a.at(t), y = b.at(t);
    ASSERT_EQ(x.has_position, y.has_position) << t;
    ASSERT_EQ(x.has_attitude, y.has_attitude) << t;
    EXPECT_EQ(x.eci.r_m, y.eci.r_m) << t;
    EXPECT_EQ(x.eci.v_m_s, y.eci.v_m_s) << t;
    EXPECT_EQ(x.attitude.q_body_from_eci.coeffs(), y.attitude.q_body_from_eci.coeffs()) << t;
    EXPECT_EQ(x.attitude.w_body_eci_rad_s, y.attitude.w_body_eci_rad_s) << t;
  }
}

TEST(TelemetryReplay, SignFlipsChangeNothing) {
  const TelemetryReplay a = TelemetryReplay::build(synth(1.0, 5.0, 10.0, 7, false));
  const TelemetryReplay b = TelemetryReplay::build(synth(1.0, 5.0, 10.0, 7, true));
  bool reported = false;
  for (const ReplayEvent& ev : b.events()) reported |= ev.kind == ReplayEventKind::SignFlips;
  EXPECT_TRUE(reported);
  for (double t = 0.0; t <= 1200.0; t += 0.7) {
    EXPECT_LT(a.at(t).attitude.q_body_from_eci.angularDistance(b.at(t).attitude.q_body_from_eci), 1e-12);
    EXPECT_LT((a.at(t).attitude.w_body_eci_rad_s - b.at(t).attitude.w_body_eci_rad_s).norm(), 1e-12);
  }
}

TEST(TelemetryReplay, DuplicatesDisorderAndNansAreHandledAndReported) {
  const Telemetry tm = synth(1.0, 5.0, 10.0);
  Telemetry messy = tm;
  std::swap(messy.samples[100], messy.samples[101]);
  messy.samples.push_back(tm.samples[500]);  // exact repeat
  TelemetrySample conflicting = tm.samples[700];
  conflicting.r_eci_m.x() += 50.0;
  messy.samples.push_back(conflicting);
  TelemetrySample nan = tm.samples[800];
  nan.t_s = 800.5;
  nan.r_eci_m.y() = std::nan("");
  nan.q_body_from_eci.w() = std::nan("");
  messy.samples.push_back(nan);
  const TelemetryReplay clean = TelemetryReplay::build(tm), rp = TelemetryReplay::build(messy);
  std::map<ReplayEventKind, std::vector<const ReplayEvent*>> of;
  for (const ReplayEvent& ev : rp.events()) of[ev.kind].push_back(&ev);
  // One report per block (position, attitude): the swapped pair and the first appended sample.
  ASSERT_EQ(of[ReplayEventKind::OutOfOrder].size(), 2u);
  for (const ReplayEvent* e : of[ReplayEventKind::OutOfOrder]) EXPECT_EQ(e->count, 2u);
  EXPECT_EQ(of[ReplayEventKind::Duplicate].size(), 3u);  // 500's state and attitude, 700's attitude
  ASSERT_EQ(of[ReplayEventKind::Conflict].size(), 1u);   // 700's state, moved 50 m
  EXPECT_EQ(of[ReplayEventKind::Conflict][0]->t_s, tm.samples[700].t_s);
  ASSERT_EQ(of[ReplayEventKind::Dropped].size(), 2u);       // the NaN sample, from both blocks
  for (const ReplayEvent* e : of[ReplayEventKind::Dropped]) EXPECT_EQ(e->t_s, 800.5);
  for (double t = 0.0; t <= 1200.0; t += 0.9) {
    EXPECT_LT((clean.at(t).eci.r_m - rp.at(t).eci.r_m).norm(), 1e-9);
    EXPECT_LT(clean.at(t).attitude.q_body_from_eci.angularDistance(rp.at(t).attitude.q_body_from_eci), 1e-12);
  }
}

/// --smooth none, every other option at its default.
ReplayOptions unsmoothed() {
  ReplayOptions o;
  o.smooth = false;
  return o;
}

TEST(TelemetryReplay, InterpolationErrorBetweenExactSamples) {
  // Noise-free samples every 10 s, --smooth none: the error between samples is the interpolant's.
  const TelemetryReplay rp = TelemetryReplay::build(synth(10.0, 0.0, 0.0), unsmoothed());
  const Errors e = errors(rp, 5.0, 1195.0, 1.0);
  // Positions alone (no velocity): the C2 cubic spline of 001.
  Telemetry no_v = synth(10.0, 0.0, 0.0);
  for (TelemetrySample& s : no_v.samples) s.has_velocity = false;
  const Errors ev = errors(TelemetryReplay::build(no_v, unsmoothed()), 5.0, 1195.0, 1.0);
  const Errors inner = errors(rp, 25.0, 1175.0, 1.0);  // away from the estimated end slopes
  std::printf("[ figures ] 10 s exact samples: orbit-aware position max %.3g m, spline-only position max %.3g m, "
              "attitude MRP spline max %.3g arcsec (%.3g arcsec beyond 25 s from the ends)\n", e.pos_max_m, ev.pos_max_m,
              e.att_max_arcsec, inner.att_max_arcsec);
  EXPECT_LT(e.pos_max_m, 0.5);  // two-body truth against the J2 model of the blend
  EXPECT_LT(ev.pos_max_m, 0.05);
  EXPECT_LT(e.att_max_arcsec, 1.0);
  EXPECT_LT(inner.att_max_arcsec, 0.5);  // h^4 |sigma""""| / 384 x 4 ~ 0.26 arcsec for this motion
}

TEST(TelemetryReplay, OrbitAwareReplayOfHourlyIssSamplesStaysOnTheOrbit) {
  VIZIR_REQUIRE_SHARED_CCSDS();
  // Leave-one-out on the real ISS ephemeris: replay the samples every 2 h, compare at the odd
  // hours with the file's own (JSC) states; and check that the hourly replay never enters the Earth.
  const Telemetry iss = readOem(test::sharedCcsds("ISS.resampled.truncated.txt"));
  Telemetry even = iss;
  even.samples.clear();
  for (size_t k = 0; k < iss.samples.size(); k += 2) even.samples.push_back(iss.samples[k]);
  const TelemetryReplay rp = TelemetryReplay::build(even);
  double worst = 0.0;
  for (size_t k = 1; k + 1 < iss.samples.size(); k += 2)
    worst = std::max(worst, (rp.at(iss.samples[k].t_s).eci.r_m - iss.samples[k].r_eci_m).norm());
  const TelemetryReplay hourly = TelemetryReplay::build(iss);
  double min_radius = 1e30, max_radius = 0.0;
  for (double t = 0.0; t <= 86400.0; t += 30.0) {
    const double r = hourly.at(t).eci.r_m.norm();
    min_radius = std::min(min_radius, r);
    max_radius = std::max(max_radius, r);
  }
  std::printf("[ figures ] ISS OEM, 2 h samples, orbit-aware replay at the left-out hours: max error %.1f m; "
              "hourly replay radius %.1f .. %.1f km\n", worst, min_radius / 1e3, max_radius / 1e3);
  EXPECT_LT(worst, 2000.0);
  EXPECT_GT(min_radius, 6378137.0 + 350e3);  // ISS at ~410-420 km: never through the Earth
  EXPECT_LT(max_radius, 6378137.0 + 450e3);
}

TEST(TelemetryReplay, OrbitalFrameSunAndMoonAtEachSample) {
  Telemetry tm = synth(1.0, 0.0, 0.0);
  EXPECT_FALSE(TelemetryReplay::build(tm).at(100.0).has_sky);  // no epoch: no Sun, no Moon
  EXPECT_TRUE(TelemetryReplay::build(tm).at(100.0).has_orbital_frame);
  tm.epoch_utc = JulianDate2{2460000.5, 0.25};
  const TelemetryReplay rp = TelemetryReplay::build(tm);
  const MissionClock clock(*tm.epoch_utc);
  const Truth truth;
  double worst_frame = 0.0;
  for (double t = 3.3; t < 1200.0; t += 97.1) {
    const ReplaySample s = rp.at(t);
    ASSERT_TRUE(s.has_orbital_frame && s.has_sky);
    const StateEci x = truth.state(t);
    const Eigen::Matrix3d R = R_orbital_from_frame(x.r_m, x.v_m_s);
    worst_frame = std::max(worst_frame, s.q_orbital_from_eci.angularDistance(Eigen::Quaterniond(R)));
    // Y_o is radial: the orbital frame maps r-hat onto +Y.
    EXPECT_LT((s.q_orbital_from_eci * s.eci.r_m.normalized() - Eigen::Vector3d::UnitY()).norm(), 1e-12);
    EXPECT_LT((s.sun_eci - sunDirectionEci(clock.tt(t))).norm(), 1e-15);
    EXPECT_LT((s.moon_eci - moonDirectionFrom(s.eci.r_m, clock.tt(t))).norm(), 1e-15);
    // Orbital axes: the direction-cosine matrix of the replayed r, v (not TRIAD) gives the same.
    const Eigen::Matrix3d R_replayed = R_orbital_from_frame(s.eci.r_m, s.eci.v_m_s);
    EXPECT_LT((s.sun_orbital - R_replayed * s.sun_eci).norm(), 1e-12);
    EXPECT_LT((s.moon_orbital - R_replayed * s.moon_eci).norm(), 1e-12);
    EXPECT_NEAR(s.sun_orbital.norm(), 1.0, 1e-12);
  }
  std::printf("[ figures ] noise-free replay orbital frame vs truth: max %.2e rad\n", worst_frame);
  EXPECT_LT(worst_frame, 1e-6);  // rad: the replayed orbit's error, not the frame's
}

TEST(TelemetryReplay, NoOrbitalFrameWithoutPositions) {
  Telemetry tm = synth(1.0, 0.0, 0.0);
  for (TelemetrySample& s : tm.samples) s.has_position = s.has_velocity = false;
  tm.epoch_utc = JulianDate2{2460000.5, 0.25};
  const ReplaySample s = TelemetryReplay::build(tm).at(100.0);
  EXPECT_TRUE(s.has_attitude);
  EXPECT_FALSE(s.has_orbital_frame || s.has_sky);
}

}  // namespace
}  // namespace vizir
