// Guidance core: one 80 s route of the demo mission at 100 Hz with all outputs (goal:
// <= 20 ms a route on one core). Law evaluation (GuidancePlan::compute) and sampling with every
// output column (GuidancePlan::sample + CSV text) are measured separately and together.
#include <benchmark/benchmark.h>

#include "core/guidance/guidance_csv.hpp"
#include "core/guidance/guidance_plan.hpp"
#include "core/mission/mission_json.hpp"

namespace vizir {
namespace {

const Mission& demo() {
  static const Mission m = loadMission(std::string(VIZIR_SOURCE_DIR) + "/resources/missions/demo.json");
  return m;
}

void routeAt100Hz(benchmark::State& state, int route, bool compute, bool sample) {
  GuidanceOptions opt;
  opt.only_route = route;
  std::shared_ptr<const GuidancePlan> plan = GuidancePlan::compute(demo(), opt);
  for (auto _ : state) {
    if (compute) plan = GuidancePlan::compute(demo(), opt);
    if (sample) {
      const RouteGuidance& r = plan->routes().front();
      size_t bytes = 0;
      for (double t : outputTimes(r.t0_s, r.t1_s, 0.01))
        bytes += guidanceCsvRow(plan->sample(r, t), plan->environment().camera()).text().size();
      benchmark::DoNotOptimize(bytes);
    }
  }
  state.counters["samples"] = 8001;
}

void BM_AlignmentRoute_Compute(benchmark::State& s) { routeAt100Hz(s, 0, true, false); }
void BM_AlignmentRoute_Sample100Hz(benchmark::State& s) { routeAt100Hz(s, 0, false, true); }
void BM_AlignmentRoute_All(benchmark::State& s) { routeAt100Hz(s, 0, true, true); }
void BM_OrthodromicRoute_All(benchmark::State& s) { routeAt100Hz(s, 1, true, true); }
void BM_ZeroPitchRoute_All(benchmark::State& s) { routeAt100Hz(s, 2, true, true); }
// Sampling only (no CSV text), to tell the physics from the number formatting.
void BM_AlignmentRoute_SampleNoText(benchmark::State& state) {
  GuidanceOptions opt;
  opt.only_route = 0;
  const auto plan = GuidancePlan::compute(demo(), opt);
  const RouteGuidance& r = plan->routes().front();
  for (auto _ : state)
    for (double t : outputTimes(r.t0_s, r.t1_s, 0.01)) benchmark::DoNotOptimize(plan->sample(r, t));
}
BENCHMARK(BM_AlignmentRoute_SampleNoText)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AlignmentRoute_Compute)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AlignmentRoute_Sample100Hz)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AlignmentRoute_All)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OrthodromicRoute_All)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ZeroPitchRoute_All)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace vizir
