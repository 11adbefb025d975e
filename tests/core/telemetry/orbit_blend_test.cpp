// core/telemetry/orbit_blend: exact at its samples (r and v), on a two-body circular orbit the
// analytic positions between samples 20 min apart to millimetres, and under J2 the states of a
// fine independent integration (RK4 at 1 s written here) where a cubic Hermite through the
// same samples is kilometres off.
#include <gtest/gtest.h>

#include <cmath>

#include "core/earth/constants.hpp"
#include "core/math/hermite.hpp"
#include "core/telemetry/orbit_blend.hpp"

namespace vizir {
namespace {

const double kR = 6378137.0 + 600e3;

StateEci circular(double t) {
  const double n = std::sqrt(kEarthMu_m3_s2 / (kR * kR * kR)), c = std::cos(n * t), s = std::sin(n * t);
  const double inc = 1.7;  // rad
  const Eigen::Vector3d e1(1, 0, 0), e2(0, std::cos(inc), std::sin(inc));
  return {kR * (c * e1 + s * e2), kR * n * (-s * e1 + c * e2), Eigen::Vector3d::Zero()};
}

/// The blend's samples (r, v) of states.
std::vector<StateRvEci> rv(const std::vector<StateEci>& x) {
  std::vector<StateRvEci> out;
  for (const StateEci& s : x) out.push_back({s.r_m, s.v_m_s});
  return out;
}

TEST(OrbitBlend, TwoBodyCircularOrbitBetweenSparseSamples) {
  const GravityJ2 two_body{kEarthMu_m3_s2, 0.0, kEarthJ2Radius_m};
  std::vector<double> t;
  std::vector<StateEci> x;
  for (int k = 0; k <= 5; ++k) {
    t.push_back(1200.0 * k);
    x.push_back(circular(1200.0 * k));
  }
  const OrbitBlend b(t, rv(x), two_body);
  double worst_r = 0.0, worst_v = 0.0, at_samples = 0.0;
  for (double tt = 0.0; tt <= 6000.0; tt += 37.0) {
    worst_r = std::max(worst_r, (b.at(tt).r_m - circular(tt).r_m).norm());
    worst_v = std::max(worst_v, (b.at(tt).v_m_s - circular(tt).v_m_s).norm());
  }
  for (size_t k = 0; k < t.size(); ++k)
    at_samples = std::max(at_samples, (b.at(t[k]).r_m - x[k].r_m).norm() + (b.at(t[k]).v_m_s - x[k].v_m_s).norm());
  std::printf("[ figures ] orbit blend, two-body, samples every 1200 s: %.3g m, %.3g m/s\n", worst_r, worst_v);
  EXPECT_LT(at_samples, 1e-6);
  EXPECT_LT(worst_r, 5e-3);
  EXPECT_LT(worst_v, 5e-6);
  // Clamped outside the span.
  EXPECT_LT((b.at(-100.0).r_m - x.front().r_m).norm(), 1e-6);
  EXPECT_LT((b.at(7000.0).r_m - x.back().r_m).norm(), 1e-6);
}

TEST(OrbitBlend, J2OrbitFollowsAFineIntegrationWhereACubicDoesNot) {
  const GravityJ2 g{kEarthMu_m3_s2, kEarthJ2, kEarthJ2Radius_m};
  // Truth: RK4 at 1 s from the circular state (J2 perturbs it).
  std::vector<StateEci> fine;
  StateEci s = circular(0.0);
  for (int k = 0; k <= 3600; ++k) {
    fine.push_back(s);
    auto f = [&](const Eigen::Vector3d& r) { return g.acceleration_m_s2(r); };
    const double h = 1.0;
    const Eigen::Vector3d r1 = s.r_m, v1 = s.v_m_s, a1 = f(r1);
    const Eigen::Vector3d r2 = r1 + 0.5 * h * v1, v2 = v1 + 0.5 * h * a1, a2 = f(r2);
    const Eigen::Vector3d r3 = r1 + 0.5 * h * v2, v3 = v1 + 0.5 * h * a2, a3 = f(r3);
    const Eigen::Vector3d r4 = r1 + h * v3, v4 = v1 + h * a3, a4 = f(r4);
    s.r_m = r1 + h / 6 * (v1 + 2 * v2 + 2 * v3 + v4);
    s.v_m_s = v1 + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
  }
  std::vector<double> t;
  std::vector<StateEci> x;
  for (int k = 0; k <= 3600; k += 600) {
    t.push_back(k);
    x.push_back(fine[static_cast<size_t>(k)]);
  }
  const OrbitBlend b(t, rv(x), g);
  double worst = 0.0, worst_cubic = 0.0;
  for (int k = 0; k <= 3600; k += 10) {
    worst = std::max(worst, (b.at(k).r_m - fine[static_cast<size_t>(k)].r_m).norm());
    const size_t i = std::min<size_t>(static_cast<size_t>(k / 600), x.size() - 2);
    const Hermite3d c = cubicHermite(x[i].r_m, x[i].v_m_s, x[i + 1].r_m, x[i + 1].v_m_s, 600.0, k - t[i]);
    worst_cubic = std::max(worst_cubic, (c.p - fine[static_cast<size_t>(k)].r_m).norm());
  }
  std::printf("[ figures ] orbit blend under J2, samples every 600 s: %.3g m (cubic Hermite %.3g m)\n", worst, worst_cubic);
  EXPECT_LT(worst, 0.05);
  EXPECT_GT(worst_cubic, 1000.0);
}

}  // namespace
}  // namespace vizir
