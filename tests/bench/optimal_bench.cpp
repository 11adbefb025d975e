// The optimal program (002 §5): imv-map on a 141 x 141 grid (goal: <= 1 s on 2 cores), and the
// cost of one attitude sample of the optimal laws against the alignment / route-following laws
// (goal: within 3x).
#include <benchmark/benchmark.h>

#include "core/earth/constants.hpp"
#include "core/guidance/alignment_law.hpp"
#include "core/guidance/optimal/imv_map.hpp"
#include "core/guidance/optimal/optimal_path_law.hpp"
#include "core/guidance/optimal/optimal_track_law.hpp"
#include "core/guidance/route_following_law.hpp"
#include "core/mission/mission_json.hpp"
#include "core/route/geodesic_route.hpp"

namespace vizir {
namespace {

const Mission& seedMission() {
  static const Mission m = loadMission(std::string(VIZIR_SOURCE_DIR) + "/resources/missions/seed002_fig5.json");
  return m;
}

const GuidanceEnvironment& seedEnv() {
  static const GuidanceEnvironment env(seedMission(), 0.0, 100.0);
  return env;
}

void BM_ImvMap141(benchmark::State& state) {
  ImvMapOptions o;
  o.law = state.range(0) ? MapLaw::Optimal : MapLaw::Alignment;
  o.grid_deg = 70.0;
  o.step_deg = 1.0;
  o.reference_array = 1;
  o.threads = 2;
  for (auto _ : state) benchmark::DoNotOptimize(computeImvMap(seedEnv(), o));
}
BENCHMARK(BM_ImvMap141)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// One q_cam_from_ecef at a time between nodes (one RK4 step of the law's rate: the per-sample
// cost of an integrated law).
void BM_TrackSample(benchmark::State& state) {
  const GuidanceEnvironment& env = seedEnv();
  const double pitch = 10 * kDegToRad, roll = -30 * kDegToRad;
  std::unique_ptr<AttitudeLaw> law;
  if (state.range(0))
    law = std::make_unique<OptimalTrackLaw>(env, pitch, roll, std::nullopt, 1, 0.0, 20.0);
  else
    law = std::make_unique<AlignmentLaw>(env, trackStartAttitude(env, env.at(0.0), pitch, roll, std::nullopt),
                                         1, 0.0, 20.0);
  double t = 0.013;
  for (auto _ : state) {
    benchmark::DoNotOptimize(law->q_cam_from_ecef(t));
    t = t > 19.0 ? 0.013 : t + 0.37;
  }
}
BENCHMARK(BM_TrackSample)->Arg(0)->Arg(1);

void BM_PathSample(benchmark::State& state) {
  static const Mission demo = loadMission(std::string(VIZIR_SOURCE_DIR) + "/resources/missions/demo.json");
  static const GuidanceEnvironment env(demo, 600.0, 900.0);
  const RouteSpec& r = demo.routes[1];
  const GeodesicRoute curve(env.ellipsoid(), r.points_deg[0].lat_deg * kDegToRad,
                            r.points_deg[0].lon_deg * kDegToRad, r.points_deg[1].lat_deg * kDegToRad,
                            r.points_deg[1].lon_deg * kDegToRad, 0.0);
  const std::shared_ptr<const AttitudeLaw> law =
      makePathLaw(env, curve, r.start_s, 60.0, 1.0, state.range(0) ? LawKind::Optimal : LawKind::RouteFollowing, 1, 0.0)
          .law;
  double t = r.start_s + 0.013;
  for (auto _ : state) {
    benchmark::DoNotOptimize(law->q_cam_from_ecef(t));
    t = t > r.start_s + 50.0 ? r.start_s + 0.013 : t + 0.37;
  }
}
BENCHMARK(BM_PathSample)->Arg(0)->Arg(1);

}  // namespace
}  // namespace vizir
