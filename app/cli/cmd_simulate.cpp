// vizir-cli simulate SCENARIO --out sim.csv [--step S] [--route N] [--summary summary.json]
//   [--monte-carlo N --seed S [--shard i/n] ...] (Monte Carlo: cmd_simulate_mc.cpp)
#include <iostream>

#include "app/cli/command.hpp"
#include "app/cli/progress_printer.hpp"
#include "app/cli/simulate_mc.hpp"
#include "core/guidance/guidance_plan.hpp"
#include "core/io/atomic_file.hpp"
#include "core/mission/mission_json.hpp"
#include "core/simulation/sim_csv.hpp"
#include "core/simulation/route_simulation.hpp"
#include "core/simulation/sim_summary.hpp"

namespace vizir::cli {
namespace {

int runSimulate(const std::vector<std::string>& argv) {
  const Args args(argv, simulateValueOptions(), {});
  if (args.positional().size() != 1)
    throw InputError("usage: vizir-cli simulate SCENARIO --out sim.csv (see --help)");
  const Mission mission = loadMission(args.positional()[0]);
  GuidanceOptions goptions;
  if (args.has("route")) goptions.only_route = args.integer("route", 0, 0, 1 << 20);
  if (args.has("monte-carlo")) return runMonteCarlo(args, mission, goptions);

  SimulationOptions options;
  if (args.has("step")) options.output_step_s = args.number("step", 0.0, 1e-4, 3600.0);
  const std::string out_path = args.value("out").value_or("sim.csv");
  const Progress progress = terminalProgress("simulate");
  const auto plan = GuidancePlan::compute(mission, goptions, progress);
  std::vector<RouteSimulation> sims;
  try {
    sims = simulatePlan(mission, *plan, options, progress);
  } catch (const NoSolutionError&) {
    throw;
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (options.output_step_s && what.find("output step") != std::string::npos)
      throw InputError("option --step: " + what);
    throw;
  }
  AtomicOutputFile out(out_path);
  writeCsvHeader(out.stream(), simCsvColumns());
  for (const RouteSimulation& s : sims)
    for (const SimRow& row : s.rows) writeCsvRow(out.stream(), simCsvRow(row, plan->environment().camera()));
  if (const auto summary = args.value("summary")) {
    // Both files appear together: the summary is renamed first, the CSV right after.
    writeFileAtomic(*summary, simulationSummaryJson(sims).dump(2) + "\n");
  }
  out.commit();
  endProgress();
  return 0;
}

const CommandRegistration kSimulate{Command{
    "simulate", "closed-loop attitude simulation along the guidance (CSV, summary JSON, Monte Carlo)",
    "usage: vizir-cli simulate SCENARIO [--out sim.csv] [--step S] [--route N]\n"
    "                          [--summary summary.json]\n"
    "       vizir-cli simulate SCENARIO --monte-carlo N [--seed S] [--shard i/n]\n"
    "                          [--out runs.csv] [--summary percentiles.json] [spreads]\n\n"
    "Simulates the attitude control loop (seed 000: rigid body, wheels or ideal torquer, PD\n"
    "Lyapunov controller, disturbances) along the guidance: one loop from the first route's\n"
    "start to the last route's end through the slews between routes, from\n"
    "simulation.initial_*_error at the start (--route N: that route alone, from its start).\n"
    "Before running, the torque each route's guidance needs is checked\n"
    "against the actuators: a route they can never follow is an error (exit 2) naming the time.\n"
    "sim.csv has the columns of guidance.csv with the simulated attitude (route -1 on slews),\n"
    "then torques, disturbances, wheel momentum, pointing (geodesic distance on the ellipsoid)\n"
    "and IMV errors (README). --step S: output every S\n"
    "seconds, a multiple of controller.period_s (default: the period). --summary writes the\n"
    "figures of interfaces.md beside the analytic bounds and estimates of 000 §3.3-3.5: maxima\n"
    "over the imaging routes (slews excluded), saturated_fraction over the whole simulated time\n"
    "(slews included), and one entry per route and slew.\n\n"
    + monteCarloUsage(),
    runSimulate}};

}  // namespace
}  // namespace vizir::cli
