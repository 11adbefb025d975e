#include "core/planning/plan_output.hpp"

#include "core/guidance/guidance_csv.hpp"
#include "core/io/run_files.hpp"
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
  // The three outputs declared (and checked) first, written complete, then renamed together.
  RunFiles files;
  for (const char* name : {"guidance.csv", "sim.csv", "summary.json"}) files.output("export", base + name);
  writeGuidanceCsv(files.stream(base + "guidance.csv"), *computed.plan, guidance_step_s);
  writeSimCsv(files.stream(base + "sim.csv"), *computed.plan, computed.simulation);
  files.write(base + "summary.json", simSummaryText(computed.simulation));
  files.commit();
}

}  // namespace vizir
