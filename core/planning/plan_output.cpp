#include "core/planning/plan_output.hpp"

#include <sstream>

#include "core/guidance/guidance_csv.hpp"
#include "core/io/atomic_file.hpp"
#include "core/util/errors.hpp"
#include "core/simulation/sim_csv.hpp"
#include "core/simulation/sim_summary.hpp"

namespace vizir {

void writeGuidanceCsv(std::ostream& out, const GuidancePlan& plan, double step_s) {
  writeCsvHeader(out, guidanceCsvColumns());
  for (const RouteGuidance& route : plan.routes())
    for (double t : outputTimes(route.t0_s, route.t1_s, step_s))
      writeCsvRow(out, guidanceCsvRow(plan.sample(route, t), plan.environment().camera()));
}

void writeSimCsv(std::ostream& out, const GuidancePlan& plan, const std::vector<RouteSimulation>& sims) {
  writeCsvHeader(out, simCsvColumns());
  for (const RouteSimulation& s : sims)
    for (const SimRow& row : s.rows) writeCsvRow(out, simCsvRow(row, plan.environment().camera()));
}

std::string simSummaryText(const std::vector<RouteSimulation>& sims) {
  return simulationSummaryJson(sims).dump(2) + "\n";
}

void writeMissionFiles(const MissionPlan& computed, const std::string& dir, double guidance_step_s) {
  if (!computed.plan) throw InputError("/routes: no route has an answer: nothing to export");
  if (computed.simulation.empty())
    throw InputError(computed.simulation_error.empty() ? "the mission was not simulated"
                                                       : computed.simulation_error);
  const std::string base = dir.empty() || dir.back() == '/' ? dir : dir + "/";
  // Every file complete before any is renamed into place.
  std::ostringstream guidance, sim;
  writeGuidanceCsv(guidance, *computed.plan, guidance_step_s);
  writeSimCsv(sim, *computed.plan, computed.simulation);
  const std::string summary = simSummaryText(computed.simulation);
  writeFileAtomic(base + "summary.json", summary);
  writeFileAtomic(base + "guidance.csv", guidance.str());
  writeFileAtomic(base + "sim.csv", sim.str());
}

}  // namespace vizir
