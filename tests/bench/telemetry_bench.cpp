// One day of 1 Hz telemetry (86,400 samples, 5 m / 10 arcsec noise): build the replay
// (cleaning, sliding least-squares smoothing, orbit-aware blend, MRP spline) and sample it at
// every second. Issue 8's budget: <= 0.5 s for the whole.
#include <benchmark/benchmark.h>

#include "core/earth/constants.hpp"
#include "core/frames/orbital_frame.hpp"
#include "core/orbit/kepler_ephemeris.hpp"
#include "core/orbit/keplerian_elements.hpp"
#include "core/telemetry/replay.hpp"
#include "core/telemetry/synthesizer.hpp"

namespace {

vizir::Telemetry dayOfTelemetry() {
  using namespace vizir;
  const KeplerEphemeris orbit(
      stateFromElements(KeplerianElements{6978137.0, 0.001, 97.8 * kDegToRad, 1.0, 0.5, 0.2}, kEarthMu_m3_s2),
      0.0, kEarthMu_m3_s2);
  auto truth = [&](double t) {
    const StateEci s = orbit.stateAt(t);
    return TruthSample{std::make_pair(s.r_m, s.v_m_s),
                       Eigen::Quaterniond(R_orbital_from_frame(s.r_m, s.v_m_s))};
  };
  SynthOptions o;
  o.t1_s = 86399.0;
  return synthesizeTelemetry(truth, o, std::nullopt);
}

void BM_ReplayOneDayAt1Hz(benchmark::State& state) {
  const vizir::Telemetry tm = dayOfTelemetry();
  for (auto _ : state) {
    const vizir::TelemetryReplay rp = vizir::TelemetryReplay::build(tm);
    double sum = 0.0;
    for (double t = 0.0; t < 86399.0; t += 1.0) sum += rp.at(t).eci.r_m.x();
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * 86400);
}
BENCHMARK(BM_ReplayOneDayAt1Hz)->Unit(benchmark::kMillisecond);

}  // namespace
