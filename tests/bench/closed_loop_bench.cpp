// Cost of one simulated integration step of the closed loop with every disturbance on and four
// pyramid wheels (RK4: four derivative evaluations, two environment calls and a control update
// every 10 steps). Target: <= 2.5 us per step. The callbacks are trivial on purpose.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/control/closed_loop.hpp"

namespace {

using namespace vizir;

void BM_ClosedLoopStep(benchmark::State& state) {
  SpacecraftSpec sc;
  sc.min_torque_N_m = 1e-7;
  sc.residual_dipole_A_m2 = {0.1, -0.05, 0.08};
  sc.drag = DragSpec{0.1, 2.2, {0.05, 0.0, 0.0}};
  WheelsSpec w;
  for (const auto& a : pyramidWheelAxes(54.7356)) w.axes_body.push_back({a.x(), a.y(), a.z()});
  sc.wheels = w;
  ControllerSpec ctrl;
  DisturbancesSpec dist;
  dist.magnetic = true;
  dist.inertia_error_kg_m2 = {{{0.01, 0, 0}, {0, -0.005, 0}, {0, 0, 0.003}}};
  SimulationSpec sim;
  ClosedLoopOptions opt;
  opt.initial_attitude_error_deg = Eigen::Vector3d(0.5, -0.3, 0.2);
  opt.output_step_s = 1.0;
  const Eigen::Quaterniond q0 = Eigen::Quaterniond(0.8, 0.2, -0.4, 0.3).normalized();
  auto reference = [q0](double) { return ReferenceAttitude{q0, Eigen::Vector3d(0, 0.001, 0), Eigen::Vector3d::Zero()}; };
  auto environment = [](double t) {
    OrbitEnvironment e;
    const double u = 1.1e-3 * t;
    e.r_eci_m = 6978137.0 * Eigen::Vector3d(std::cos(u), std::sin(u), 0.0);
    e.v_eci_m_s = 7557.0 * Eigen::Vector3d(-std::sin(u), std::cos(u), 0.0);
    return e;
  };
  const ClosedLoop loop(sc, ctrl, dist, sim, reference, environment, opt);
  const double duration_s = 100.0;
  long steps = 0;
  for (auto _ : state) {
    const ClosedLoopResult r = loop.run(0.0, duration_s);
    benchmark::DoNotOptimize(r.samples.back().attitude_error_rad);
    steps += r.summary.integration_steps;
  }
  // Seconds per integration step (printed with an SI prefix, e.g. "550ns").
  state.counters["time_per_step"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ClosedLoopStep)->Unit(benchmark::kMillisecond);

}  // namespace
