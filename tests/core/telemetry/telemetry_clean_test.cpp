// core/telemetry/telemetry_clean ("nothing silently"): every repair is reported
// with its line: non-finite samples dropped, out-of-order times sorted, repeated times keep the
// first sample (a conflicting repeat says how far), quaternions normalised, a zero one dropped,
// signs made continuous; what survives is otherwise untouched.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/telemetry/telemetry_clean.hpp"

namespace vizir {
namespace {

TelemetrySample position(double t, int line, const Eigen::Vector3d& r, bool velocity = true) {
  TelemetrySample s;
  s.t_s = t;
  s.line = line;
  s.has_position = true;
  s.has_velocity = velocity;
  s.r_eci_m = r;
  s.v_eci_m_s = velocity ? Eigen::Vector3d(0, 7500.0, 0) : Eigen::Vector3d::Zero();
  return s;
}
TelemetrySample attitude(double t, int line, const Eigen::Quaterniond& q) {
  TelemetrySample s;
  s.t_s = t;
  s.line = line;
  s.has_attitude = true;
  s.q_body_from_eci = q;
  return s;
}
bool said(const std::vector<ReplayEvent>& ev, const std::string& text, int line = -1) {
  for (const ReplayEvent& e : ev)
    if (e.message.find(text) != std::string::npos && (line < 0 || e.line == line)) return true;
  return false;
}

TEST(TelemetryClean, PositionsAreSortedDeduplicatedAndFinite) {
  Telemetry tm;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  tm.samples = {position(0.0, 10, {7e6, 0, 0}), position(2.0, 11, {7e6, 2, 0}),
                position(1.0, 12, {7e6, 1, 0}),           // out of order
                position(2.0, 13, {7e6, 2, 0}),           // exact repeat
                position(2.0, 14, {7e6, 2, 5}),           // conflicting repeat, 5 m away
                position(3.0, 15, {nan, 0, 0}),           // dropped
                position(4.0, 16, {7e6, 4, 0})};
  tm.samples.push_back(attitude(0.5, 17, Eigen::Quaterniond::Identity()));  // not a position
  std::vector<ReplayEvent> ev;
  const PositionSeries p = cleanPositions(tm, ev);
  ASSERT_EQ(p.t_s, (std::vector<double>{0.0, 1.0, 2.0, 4.0}));
  EXPECT_EQ(p.line, (std::vector<int>{10, 12, 11, 16}));
  EXPECT_TRUE(p.velocity);
  EXPECT_EQ(p.x[2].r_m, Eigen::Vector3d(7e6, 2, 0));  // the first of the repeats
  EXPECT_EQ(p.x[1].v_m_s, Eigen::Vector3d(0, 7500.0, 0));
  EXPECT_TRUE(said(ev, "NaN or infinite value, sample dropped", 15));
  EXPECT_TRUE(said(ev, "1 sample(s) out of time order", 12));
  EXPECT_TRUE(said(ev, "duplicate time, repeated sample dropped", 13));
  EXPECT_TRUE(said(ev, "different state (5.000 m away), the first sample kept (line 11)", 14));
  EXPECT_EQ(ev.size(), 4u);
}

TEST(TelemetryClean, AMissingVelocityDropsThemAll) {
  Telemetry tm;
  tm.samples = {position(0.0, 1, {7e6, 0, 0}), position(1.0, 2, {7e6, 1, 0}, false), position(2.0, 3, {7e6, 2, 0})};
  std::vector<ReplayEvent> ev;
  const PositionSeries p = cleanPositions(tm, ev);
  EXPECT_FALSE(p.velocity);
  for (const StateRvEci& x : p.x) EXPECT_EQ(x.v_m_s, Eigen::Vector3d::Zero());
  EXPECT_TRUE(said(ev, "1 sample(s) without velocity"));
}

TEST(TelemetryClean, AttitudesAreNormalisedAndSignContinuous) {
  const Eigen::Quaterniond a(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()));
  const Eigen::Quaterniond b(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));
  Eigen::Quaterniond minus_b = b, scaled_a = a, zero = a;
  minus_b.coeffs() = -b.coeffs();
  scaled_a.coeffs() *= 2.0;
  zero.coeffs().setZero();
  Telemetry tm;
  tm.samples = {attitude(0.0, 1, scaled_a), attitude(1.0, 2, minus_b), attitude(2.0, 3, zero), attitude(3.0, 4, a)};
  std::vector<ReplayEvent> ev;
  const AttitudeSeries s = cleanAttitudes(tm, ev);
  ASSERT_EQ(s.t_s, (std::vector<double>{0.0, 1.0, 3.0}));
  EXPECT_NEAR(s.q_body_from_eci[0].norm(), 1.0, 1e-15);
  EXPECT_LT(s.q_body_from_eci[0].angularDistance(a), 1e-12);
  // -b became +b: continuous with the sample before it, and the same attitude.
  EXPECT_GT(s.q_body_from_eci[1].coeffs().dot(s.q_body_from_eci[0].coeffs()), 0.0);
  EXPECT_LT((s.q_body_from_eci[1].coeffs() - b.coeffs()).norm(), 1e-15);
  EXPECT_TRUE(said(ev, "zero quaternion, sample dropped", 3));
  EXPECT_TRUE(said(ev, "1 quaternion(s) not of unit norm"));
  // Flips are counted between neighbours as written (the dropped zero aside): 2a|-b and -b|a.
  EXPECT_TRUE(said(ev, "2 quaternion sign flip(s)"));
}

TEST(TelemetryClean, ConflictingAttitudeRepeatSaysHowFar) {
  const Eigen::Quaterniond a = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond b(Eigen::AngleAxisd(10.0 / 206264.80624709636, Eigen::Vector3d::UnitZ()));
  Telemetry tm;
  tm.samples = {attitude(5.0, 7, a), attitude(5.0, 8, b)};
  std::vector<ReplayEvent> ev;
  const AttitudeSeries s = cleanAttitudes(tm, ev);
  EXPECT_EQ(s.t_s.size(), 1u);
  EXPECT_TRUE(said(ev, "(10.000 arcsec away), the first sample kept (line 7)", 8));
}

}  // namespace
}  // namespace vizir
