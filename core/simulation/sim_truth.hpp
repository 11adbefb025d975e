// The closed-loop simulation as a telemetry truth (`vizir-cli simulate --telemetry`):
// the simulated body attitude of each route (ClosedLoopSample q_body_from_eci, w, eps at every
// output row) joined by the C2 quintic Hermite track (core/guidance/attitude_track.hpp), so the
// synthesiser (core/telemetry/synthesizer.hpp) can sample it at any period; the orbit comes from
// the plan's ephemeris. Outside every simulated route the attitude is absent (slews are not
// simulated). The tracks are built once; the callback is const and thread-safe.
#pragma once

#include <functional>
#include <vector>

#include "core/guidance/guidance_plan.hpp"
#include "core/simulation/route_simulation.hpp"
#include "core/telemetry/synthesizer.hpp"

namespace vizir {

/// The truth of the simulated routes; `plan` must outlive the callback. The span [t0, t1] of
/// the result covers the first simulated row to the last.
struct SimulationTruth {
  std::function<TruthSample(double)> truth;
  double t0_s = 0.0, t1_s = 0.0;
};

/// Throws InputError when no route has at least two rows.
SimulationTruth simulationTruth(const GuidancePlan& plan, const std::vector<RouteSimulation>& sims);

}  // namespace vizir
