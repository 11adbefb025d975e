#include "core/simulation/sim_truth.hpp"

#include <limits>
#include <memory>

#include "core/util/errors.hpp"

namespace vizir {

SimulationTruth simulationTruth(const GuidancePlan& plan, const std::vector<RouteSimulation>& sims) {
  auto tracks = std::make_shared<std::vector<AttitudeTrack>>();
  SimulationTruth out;
  out.t0_s = std::numeric_limits<double>::infinity();
  out.t1_s = -out.t0_s;
  for (const RouteSimulation& sim : sims) {
    std::vector<AttitudeNode> nodes;
    for (const SimRow& row : sim.rows)
      if (nodes.empty() || row.loop.t_s > nodes.back().t_s)
        nodes.push_back({row.loop.t_s, row.loop.q_body_from_eci, row.loop.w_body_eci_rad_s,
                         row.loop.eps_body_eci_rad_s2});
    if (nodes.size() < 2) continue;
    out.t0_s = std::min(out.t0_s, nodes.front().t_s);
    out.t1_s = std::max(out.t1_s, nodes.back().t_s);
    tracks->emplace_back(nodes);
  }
  if (tracks->empty()) throw InputError("simulation: no route has two output rows to make telemetry of");
  const GuidancePlan* p = &plan;
  out.truth = [tracks, p](double t) {
    TruthSample x;
    const StateEci s = p->environment().ephemeris().stateAt(t);
    x.r_v_eci = std::make_pair(s.r_m, s.v_m_s);
    for (const AttitudeTrack& track : *tracks)
      if (t >= track.startTime_s() && t <= track.endTime_s()) {
        x.q_body_from_eci = track.at(t).q;
        break;
      }
    return x;
  };
  return out;
}

}  // namespace vizir
