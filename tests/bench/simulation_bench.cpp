// The closed loop through the full wiring of `vizir-cli simulate`: the reference from the
// guidance plan (track + Earth rotation + mount) and the environment from the plan's ephemeris
// (J2 numerical) and Earth rotation, every disturbance on, four pyramid wheels with a dead band.
//   BM_SimulatedStep: one route of the demo mission (80 s at 0.01 s); time_per_step is the
//     cost of one integration step (goal <= 2.5 us).
//   BM_SimulatedOrbit: 5600 s at 0.01 s with the same loop, wall time per orbit (goal < 1.5 s);
//     the reference is held at the route's end attitude past the route (clamped).
#include <benchmark/benchmark.h>

#include "core/control/closed_loop.hpp"
#include "core/mission/mission_json.hpp"
#include "core/simulation/plan_reference.hpp"

namespace {

using namespace vizir;

struct Wired {
  Mission mission;
  std::shared_ptr<const GuidancePlan> plan;
  Wired() {
    mission = loadMission(std::string(VIZIR_SOURCE_DIR) + "/resources/missions/demo.json");
    mission.spacecraft.residual_dipole_A_m2 = {0.1, -0.05, 0.08};
    mission.spacecraft.drag = DragSpec{0.1, 2.2, {0.05, 0.0, 0.0}};
    WheelsSpec w;
    for (const auto& a : pyramidWheelAxes(54.7356)) w.axes_body.push_back({a.x(), a.y(), a.z()});
    mission.spacecraft.wheels = w;
    mission.disturbances.magnetic = true;
    mission.disturbances.inertia_error_kg_m2 = {{{0.01, 0, 0}, {0, -0.005, 0}, {0, 0, 0.003}}};
    // A later route makes the plan's ephemeris and Earth rotation cover one orbit (5600 s) from
    // route 1's start; only route 1's guidance is computed.
    RouteSpec later = mission.routes[0];
    later.start_s = mission.routes[1].start_s + 5700.0;
    later.duration_s = 10.0;
    mission.routes.push_back(later);
    plan = GuidancePlan::compute(mission, GuidanceOptions::routeOnly(1));
  }
  ClosedLoop loop() const {
    ClosedLoopOptions o;
    o.output_step_s = 1.0;
    const RouteGuidance& route = plan->routes()[0];
    return ClosedLoop(mission.spacecraft, mission.controller, mission.disturbances, mission.simulation,
                      routeReference(*plan, route, cameraFromBody(mission.camera)), planEnvironment(*plan), o);
  }
};

const Wired& wired() {
  static const Wired w;
  return w;
}

void BM_SimulatedStep(benchmark::State& state) {
  const ClosedLoop loop = wired().loop();
  const RouteGuidance& route = wired().plan->routes()[0];
  long steps = 0;
  for (auto _ : state) {
    const ClosedLoopResult r = loop.run(route.t0_s, route.t1_s);
    benchmark::DoNotOptimize(r.samples.back().attitude_error_rad);
    steps += r.summary.integration_steps;
  }
  state.counters["time_per_step"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SimulatedStep)->Unit(benchmark::kMillisecond);

void BM_SimulatedOrbit(benchmark::State& state) {
  const ClosedLoop loop = wired().loop();
  const double t0 = wired().plan->routes()[0].t0_s;
  for (auto _ : state) {
    const ClosedLoopResult r = loop.run(t0, t0 + 5600.0);
    benchmark::DoNotOptimize(r.samples.back().attitude_error_rad);
  }
}
BENCHMARK(BM_SimulatedOrbit)->Unit(benchmark::kSecond)->Iterations(2);

}  // namespace
