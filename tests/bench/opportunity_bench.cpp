// One day of ten targets (resources/targets/demo_targets.geojson on the demo mission;
// goal: well under a second): the windows alone, the whole `opportunities` computation (each
// window's route and its guidance), and, as the baseline of the same process, the ephemeris and
// Earth rotation of the day (GuidanceEnvironment) that both start with. Report the ratios.
#include <benchmark/benchmark.h>

#include "core/mission/mission_json.hpp"
#include "core/mission/targets_geojson.hpp"
#include "core/opportunity/opportunities.hpp"

namespace {
using namespace vizir;

const Mission& demo() {
  static const Mission m = loadMission(VIZIR_SOURCE_DIR "/resources/missions/demo.json");
  return m;
}
const std::vector<TargetSpec>& targets() {
  static const auto t = loadTargetsGeoJson(VIZIR_SOURCE_DIR "/resources/targets/demo_targets.geojson");
  return t;
}

void BM_DayEnvironment(benchmark::State& st) {
  for (auto _ : st) benchmark::DoNotOptimize(GuidanceEnvironment(demo(), 0.0, 86400.0).at(43200.0));
}
BENCHMARK(BM_DayEnvironment)->Unit(benchmark::kMillisecond);

void BM_DayWindowsTenTargets(benchmark::State& st) {
  OpportunityOptions o;
  o.evaluate_routes = false;
  for (auto _ : st) benchmark::DoNotOptimize(computeOpportunities(demo(), targets(), 0.0, 86400.0, o));
}
BENCHMARK(BM_DayWindowsTenTargets)->Unit(benchmark::kMillisecond);

void BM_DayOpportunitiesTenTargets(benchmark::State& st) {
  size_t n = 0;
  for (auto _ : st) n = computeOpportunities(demo(), targets(), 0.0, 86400.0).size();
  st.counters["windows"] = static_cast<double>(n);
}
BENCHMARK(BM_DayOpportunitiesTenTargets)->Unit(benchmark::kMillisecond);

}  // namespace
