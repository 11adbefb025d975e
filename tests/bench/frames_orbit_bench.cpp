// Benchmarks of the frame, orbit and Earth primitives the guidance loop calls per sample.
// Compare BM_EarthRotationCached with BM_EarthRotationDirect (eraC2t06a) for the ratio.
#include <benchmark/benchmark.h>

#include "core/earth/constants.hpp"
#include "core/earth/ray_ellipsoid.hpp"
#include "core/frames/earth_rotation.hpp"
#include "core/orbit/kepler_ephemeris.hpp"
#include "core/orbit/keplerian_elements.hpp"
#include "core/orbit/make_ephemeris.hpp"

namespace {
using namespace vizir;

JulianDate2 epoch() { return *utcToJulianDate(*parseUtcIso8601("2026-03-20T10:00:00Z")); }

void BM_EarthRotationCached(benchmark::State& st) {
  EarthRotation er(epoch());
  er.prepare(0.0, 86400.0);
  double t = 0.0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(er.R_ecef_from_eci(t));
    t += 0.37;
    if (t > 86400.0) t = 0.0;
  }
}
BENCHMARK(BM_EarthRotationCached);

void BM_EarthRotationDirect(benchmark::State& st) {
  EarthRotation er(epoch());
  double t = 0.0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(er.R_ecef_from_eci_direct(t));
    t += 0.37;
  }
}
BENCHMARK(BM_EarthRotationDirect);

void BM_EphemerisJ2StateAt(benchmark::State& st) {
  const MissionClock c(epoch());
  OrbitSpec o;
  auto eph = makeEphemeris(o, c, 0.0, 86400.0);
  double t = 0.0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(eph->stateAt(t));
    t += 0.37;
    if (t > 86400.0) t = 0.0;
  }
}
BENCHMARK(BM_EphemerisJ2StateAt);

void BM_EphemerisJ2BuildOneDay(benchmark::State& st) {
  const MissionClock c(epoch());
  OrbitSpec o;
  for (auto _ : st) benchmark::DoNotOptimize(makeEphemeris(o, c, 0.0, 86400.0));
}
BENCHMARK(BM_EphemerisJ2BuildOneDay)->Unit(benchmark::kMillisecond);

void BM_EphemerisKeplerStateAt(benchmark::State& st) {
  const KeplerEphemeris k(stateFromElements({6978137.0, 0.01, 1.7, 0.3, 0.5, 0.2}, kEarthMu_m3_s2),
                          0.0, kEarthMu_m3_s2);
  double t = 0.0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(k.stateAt(t));
    t += 0.37;
  }
}
BENCHMARK(BM_EphemerisKeplerStateAt);

void BM_RayIntersection(benchmark::State& st) {
  const Ellipsoid e = Ellipsoid::wgs84();
  const Eigen::Vector3d o(6978137.0, 1000.0, 2000.0);
  Eigen::Vector3d d(-1.0, 0.1, 0.05);
  for (auto _ : st) {
    benchmark::DoNotOptimize(intersectRay(e, o, d));
    d.y() = -d.y();
  }
}
BENCHMARK(BM_RayIntersection);

}  // namespace
