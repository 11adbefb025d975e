// Benchmarks of the route pieces: a curve route's point and tangent (the route-following law
// calls both ~4 times per RK4 step), one slew's planning check, and the MRP representation of
// the demo's 80 s table-1 route.
#include <benchmark/benchmark.h>

#include "core/guidance/guidance_plan.hpp"
#include "core/guidance/guidance_representation.hpp"
#include "core/guidance/slew.hpp"
#include "core/mission/mission_json.hpp"
#include "core/route/spline_route.hpp"

namespace {
using namespace vizir;

const std::vector<LatLonDeg> kPoints{{54.0, 36.0}, {54.5, 36.8}, {55.2, 37.1}, {55.6, 38.2}};

void BM_SplineRoutePointAndTangent(benchmark::State& st) {
  const Ellipsoid earth = Ellipsoid::wgs84();
  const auto route = SplineRoute::fromDegrees(earth, kPoints, 0.0);
  double s = 0.0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(route->point_ecef_m(s));
    benchmark::DoNotOptimize(route->tangent_ecef(s));
    s += 1234.5;
    if (s > route->length_m()) s = 0.0;
  }
}
BENCHMARK(BM_SplineRoutePointAndTangent);

std::shared_ptr<const GuidancePlan> demoPlan() {
  static const auto plan = GuidancePlan::compute(loadMission(VIZIR_SOURCE_DIR "/resources/missions/demo.json"));
  return plan;
}

void BM_SlewPeaks(benchmark::State& st) {
  const auto plan = demoPlan();
  const RouteGuidance& a = plan->routes()[0];
  const RouteGuidance& b = plan->routes()[2];
  const SlewLimits lim = SlewLimits::fromMission(loadMission(VIZIR_SOURCE_DIR "/resources/missions/demo.json"));
  const SlewEnd from{a.t1_s, a.track.at(a.t1_s)}, to{b.t0_s, b.track.at(b.t0_s)};
  for (auto _ : st) benchmark::DoNotOptimize(Slew(plan->environment(), from, to).peaks(lim));
}
BENCHMARK(BM_SlewPeaks)->Unit(benchmark::kMicrosecond);

void BM_MrpRepresentation80s(benchmark::State& st) {
  const auto plan = demoPlan();
  const RouteGuidance& r = plan->routes()[0];
  const InertialMotion motion = inertialMotion(*plan, r);
  for (auto _ : st) benchmark::DoNotOptimize(MrpRepresentation(motion, r.t0_s, r.t1_s, st.range(0)));
}
BENCHMARK(BM_MrpRepresentation80s)->Arg(4)->Arg(80)->Unit(benchmark::kMicrosecond);

}  // namespace
