// The tabulated Sun and Moon of the replay (replay_sky.hpp) against ERFA's series called at each
// time, over ten days from a 2026 epoch: they agree to the series' own jitter (its time argument,
// days since J2000 in one double, resolves 1.6e-7 s), and the table is smooth where the series
// called second by second is not (4th differences at 1 s: rounding only).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "core/earth/moon.hpp"
#include "core/earth/sun.hpp"
#include "core/telemetry/replay_sky.hpp"

namespace vizir {
namespace {

/// RMS over components of the 4th difference at 1 s spacing over [t0, t0 + n), / sqrt(70): the
/// sigma of white noise on the samples (a smooth signal adds ~(w h)^4, here < 1e-24).
double jitter(const std::function<Eigen::Vector3d(double)>& f, double t0, int n) {
  std::vector<Eigen::Vector3d> x;
  for (int k = 0; k < n; ++k) x.push_back(f(t0 + k));
  double sum = 0.0;
  for (int k = 2; k + 2 < n; ++k)
    sum += (x[k - 2] - 4.0 * x[k - 1] + 6.0 * x[k] - 4.0 * x[k + 1] + x[k + 2]).squaredNorm();
  return std::sqrt(sum / (3.0 * (n - 4)) / 70.0);
}

TEST(SkyTable, AgreesWithTheSeriesToItsJitterAndIsSmooth) {
  const MissionClock clock(*utcToJulianDate(*parseUtcIso8601("2026-08-28T09:00:00Z")));
  const double t0 = -1234.5, t1 = 10.0 * 86400.0;
  const SkyTable sky(clock, t0, t1);
  EXPECT_TRUE(sky.covers(t0) && sky.covers(t1) && sky.covers(0.0));
  EXPECT_FALSE(sky.covers(t0 - 1.0) || sky.covers(t1 + 1.0));
  double sun = 0.0, moon = 0.0;
  for (double t = t0; t <= t1; t += 97.3) {  // all phases between the nodes, and the ends
    const double at = std::min(t, t1);
    const JulianDate2 tt = clock.tt(at);
    sun = std::max(sun, (sky.sunDirectionEci(at) - sunDirectionEci(tt)).norm());
    const Eigen::Vector3d m = moonPositionEci_m(tt);
    moon = std::max(moon, (sky.moonPositionEci_m(at) - m).norm() / m.norm());
  }
  auto seriesSun = [&](double t) { return sunDirectionEci(clock.tt(t)); };
  auto tableSun = [&](double t) { return sky.sunDirectionEci(t); };
  auto seriesMoon = [&](double t) { return Eigen::Vector3d(moonPositionEci_m(clock.tt(t)).normalized()); };
  auto tableMoon = [&](double t) { return Eigen::Vector3d(sky.moonPositionEci_m(t).normalized()); };
  const double js = jitter(seriesSun, 5000.0, 2000), jt = jitter(tableSun, 5000.0, 2000);
  const double jms = jitter(seriesMoon, 5000.0, 2000), jmt = jitter(tableMoon, 5000.0, 2000);
  std::printf("[ figures ] tabulated vs series over 10 days: Sun %.2e rad, Moon %.2e of its distance; "
              "jitter at 1 s, series / table: Sun %.2e / %.2e, Moon %.2e / %.2e rad\n",
              sun, moon, js, jt, jms, jmt);
  EXPECT_LT(sun, 1e-13);   // the series' jitter: ~1e-14 RMS
  EXPECT_LT(moon, 3e-12);  // ~1.2e-13 RMS
  EXPECT_LT(jt, 0.2 * js);
  EXPECT_LT(jmt, 0.2 * jms);
}

}  // namespace
}  // namespace vizir
