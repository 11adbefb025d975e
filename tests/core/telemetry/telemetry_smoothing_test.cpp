// core/telemetry/telemetry_smoothing on synthetic truth (behaviour, not internals): 1 Hz
// positions of a circular orbit with 5 m noise per axis come out several times closer to the
// truth, with velocities from the fit; noise-free samples stay on the truth; a 1 km outlier is
// rejected and reported at its time and line; sparse samples are left alone; attitudes of a
// constant-rate rotation with 10 arcsec noise come out closer, with the true rate.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/earth/constants.hpp"
#include "core/telemetry/telemetry_smoothing.hpp"

namespace vizir {
namespace {

const double kR = 6378137.0 + 600e3;

StateEci circular(double t) {
  const double n = std::sqrt(kEarthMu_m3_s2 / (kR * kR * kR)), c = std::cos(n * t), s = std::sin(n * t);
  const Eigen::Vector3d e1(1, 0, 0), e2(0, std::cos(1.7), std::sin(1.7));
  return {kR * (c * e1 + s * e2), kR * n * (-s * e1 + c * e2), Eigen::Vector3d::Zero()};
}

PositionSeries positions(double step_s, int n, double noise_m, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  PositionSeries p;
  p.velocity = false;
  for (int i = 0; i < n; ++i) {
    const double t = step_s * i;
    p.t_s.push_back(t);
    p.x.push_back({circular(t).r_m + noise_m * Eigen::Vector3d(n01(rng), n01(rng), n01(rng)),
                   Eigen::Vector3d::Zero()});
    p.line.push_back(100 + i);
  }
  return p;
}

double rmsPosition(const PositionSeries& p, const std::vector<StateRvEci>& x, bool velocity) {
  double s = 0.0;
  for (size_t i = 0; i < x.size(); ++i)
    s += ((velocity ? x[i].v_m_s : x[i].r_m) - (velocity ? circular(p.t_s[i]).v_m_s : circular(p.t_s[i]).r_m)).squaredNorm();
  return std::sqrt(s / double(x.size()));
}

TEST(TelemetrySmoothing, NoisyPositionsComeCloserToTheTruth) {
  const PositionSeries p = positions(1.0, 1800, 5.0, 11);
  std::vector<ReplayEvent> ev;
  PositionSeries s = p;  // smoothed in place
  const bool smoothed = smoothPositions(s, 0, s.t_s.size(), SmoothingOptions{}, ev);
  ASSERT_EQ(s.x.size(), p.x.size());
  EXPECT_TRUE(smoothed);
  const double raw = rmsPosition(p, p.x, false), out = rmsPosition(p, s.x, false);
  const double v = rmsPosition(p, s.x, true);
  std::printf("[ figures ] positions, 5 m noise at 1 Hz: RMS %.2f -> %.2f m, velocity %.3f m/s\n", raw, out, v);
  EXPECT_NEAR(raw, 5.0 * std::sqrt(3.0), 0.3);
  EXPECT_LT(out, raw / 3.0);
  EXPECT_LT(v, 0.3);  // a raw difference of 5 m samples 1 s apart is ~10 m/s off
  for (const ReplayEvent& e : ev) ADD_FAILURE() << "no sample of pure noise is an outlier: " << e.message;
}

TEST(TelemetrySmoothing, NoiseFreePositionsStayOnTheTruth) {
  const PositionSeries p = positions(1.0, 900, 0.0, 1);
  std::vector<ReplayEvent> ev;
  PositionSeries s = p;  // smoothed in place
  EXPECT_TRUE(smoothPositions(s, 0, s.t_s.size(), SmoothingOptions{}, ev));
  EXPECT_LT(rmsPosition(p, s.x, false), 0.01);
  EXPECT_LT(rmsPosition(p, s.x, true), 1e-3);
  EXPECT_TRUE(ev.empty());
}

TEST(TelemetrySmoothing, AnOutlierIsRejectedAndReported) {
  PositionSeries p = positions(1.0, 900, 5.0, 3);
  p.x[400].r_m += Eigen::Vector3d(1000.0, 0, 0);
  std::vector<ReplayEvent> ev;
  PositionSeries s = p;  // smoothed in place
  EXPECT_TRUE(smoothPositions(s, 0, s.t_s.size(), SmoothingOptions{}, ev));
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].t_s, 400.0);
  EXPECT_EQ(ev[0].line, 500);
  EXPECT_EQ(ev[0].kind, ReplayEventKind::Outlier) << ev[0].message;
  EXPECT_LT((s.x[400].r_m - circular(400.0).r_m).norm(), 10.0);  // the fit's value, not the outlier
}

TEST(TelemetrySmoothing, SparsePositionsAreLeftAlone) {
  const PositionSeries p = positions(300.0, 40, 5.0, 5);  // n T = 0.33 rad > 0.2
  std::vector<ReplayEvent> ev;
  PositionSeries s = p;  // smoothed in place
  const bool smoothed = smoothPositions(s, 0, s.t_s.size(), SmoothingOptions{}, ev);
  EXPECT_FALSE(smoothed);
  for (size_t i = 0; i < p.x.size(); ++i) EXPECT_EQ(s.x[i].r_m, p.x[i].r_m);
}

const Eigen::Vector3d kW = Eigen::Vector3d(0.3, 0.1, -0.4).normalized() * 0.004;  // rad/s, body

Eigen::Quaterniond truthQ(double t) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(-kW.norm() * t, kW.normalized())) *
         Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitY()));
}

TEST(TelemetrySmoothing, NoisyAttitudesComeCloserWithTheTrueRate) {
  std::mt19937_64 rng(17);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double sigma = 10.0 / 206264.8;  // rad per axis
  AttitudeSeries a;
  for (int i = 0; i < 600; ++i) {
    const Eigen::Vector3d e = sigma * Eigen::Vector3d(n01(rng), n01(rng), n01(rng));
    a.t_s.push_back(i);
    a.q_body_from_eci.push_back(Eigen::Quaterniond(Eigen::AngleAxisd(e.norm(), e.normalized())) * truthQ(i));
    a.line.push_back(i + 1);
  }
  std::vector<ReplayEvent> ev;
  const SmoothedAttitudes s = smoothAttitudes(a, 0, 600, SmoothingOptions{}, ev);
  const SmoothedAttitudes raw = rawAttitudes(a, 0, 600);
  EXPECT_TRUE(s.smoothed);
  EXPECT_FALSE(raw.smoothed);
  double e_raw = 0, e_out = 0, w_out = 0, w_raw = 0;
  for (int i = 0; i < 600; ++i) {
    e_raw += std::pow(a.q_body_from_eci[i].angularDistance(truthQ(i)), 2);
    e_out += std::pow(s.x[i].q_body_from_eci.angularDistance(truthQ(i)), 2);
    w_out += (s.x[i].w_body_eci_rad_s - kW).squaredNorm();
    w_raw += (raw.x[i].w_body_eci_rad_s - kW).squaredNorm();
  }
  e_raw = std::sqrt(e_raw / 600) * 206264.8, e_out = std::sqrt(e_out / 600) * 206264.8;
  w_out = std::sqrt(w_out / 600), w_raw = std::sqrt(w_raw / 600);
  std::printf("[ figures ] attitudes, 10 arcsec noise at 1 Hz: RMS %.2f -> %.2f arcsec, rate %.3g -> %.3g rad/s\n",
              e_raw, e_out, w_raw, w_out);
  EXPECT_NEAR(e_raw, 10.0 * std::sqrt(3.0), 1.5);
  EXPECT_LT(e_out, e_raw / 2.5);
  EXPECT_LT(w_out, w_raw / 5.0);
  EXPECT_TRUE(ev.empty());
}

TEST(TelemetrySmoothing, RawAttitudeRatesAreCentralDifferences) {
  AttitudeSeries a;
  for (int i = 0; i < 5; ++i) {
    a.t_s.push_back(2.0 * i);
    a.q_body_from_eci.push_back(truthQ(2.0 * i));
    a.line.push_back(i);
  }
  const SmoothedAttitudes r = rawAttitudes(a, 0, 5);
  for (const AttitudeKinematicState& x : r.x) EXPECT_LT((x.w_body_eci_rad_s - kW).norm(), 1e-14);
}

}  // namespace
}  // namespace vizir
