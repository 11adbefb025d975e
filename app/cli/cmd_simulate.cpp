// vizir-cli simulate SCENARIO --out sim.csv [--step S] [--route N] [--summary summary.json]
//   [--format csv|aem|oem] [--telemetry tm.csv [synth-telemetry's noise, period, gaps, seed]]
//   [--monte-carlo N --seed S [--shard i/n] ...] (Monte Carlo: cmd_simulate_mc.cpp)
#include <iostream>

#include "app/cli/command.hpp"
#include "app/cli/plan_report.hpp"
#include "app/cli/progress_printer.hpp"
#include "app/cli/simulate_mc.hpp"
#include "core/guidance/guidance_plan.hpp"
#include "core/io/run_files.hpp"
#include "core/mission/mission_json.hpp"
#include "core/planning/plan_output.hpp"
#include "core/simulation/sim_csv.hpp"
#include "core/simulation/route_simulation.hpp"
#include "core/simulation/sim_summary.hpp"
#include "core/simulation/sim_truth.hpp"
#include "core/telemetry/aem.hpp"
#include "core/telemetry/oem.hpp"
#include "core/telemetry/telemetry_csv.hpp"
#include "app/cli/telemetry_input.hpp"

namespace vizir::cli {
namespace {

/// The simulated motion as a CCSDS AEM (the actual q_cam_from_eci, REF_FRAME_B = INSTRUMENT_1 =
/// the camera, one segment per route, as `guidance --format aem`) or OEM (the orbit at the rows).
std::string simCcsdsText(const std::vector<RouteSimulation>& sims, const Mission& mission,
                         const std::string& format) {
  const JulianDate2 epoch = missionEpochUtc(mission);
  if (format == "aem") {
    std::vector<std::vector<AemAttitude>> segments;
    for (const RouteSimulation& sim : sims) {
      segments.emplace_back();
      for (const SimRow& row : sim.rows) segments.back().push_back({row.actual.t_s, row.actual.q_cam_from_eci});
    }
    return aemText(segments, epoch, "VIZIR", "INSTRUMENT_1",
                   "vizir simulation: INSTRUMENT_1 is the camera frame (+Z boresight, +X along the "
                   "detector columns), the simulated attitude q_cam_from_eci; one segment per route");
  }
  std::vector<OemState> states;
  for (const RouteSimulation& sim : sims)
    for (const SimRow& row : sim.rows)
      if (states.empty() || row.actual.t_s > states.back().t_s) states.push_back({row.actual.t_s, row.actual.eci});
  return oemText(states, epoch, "VIZIR");
}

int runSimulate(const std::vector<std::string>& argv) {
  const Args args(argv, simulateValueOptions(), {"sign-flips", "keep-going"});
  if (args.positional().size() != 1)
    throw InputError("usage: vizir-cli simulate SCENARIO --out sim.csv (see --help)");
  const bool monte_carlo = args.has("monte-carlo");
  const std::string file = args.positional()[0];
  const std::string out_path = args.value("out").value_or(monte_carlo ? "runs.csv" : "sim.csv");
  RunFiles files;
  files.input(file);
  files.output("out", out_path);
  if (const auto summary = args.value("summary")) files.output("summary", *summary);
  if (!monte_carlo && args.has("telemetry")) files.output("telemetry", args.require("telemetry"));
  const Mission mission = loadMissionWithRoutes(file);
  GuidanceOptions goptions;
  goptions.only_route = args.optionalInteger("route", 0, 1 << 20);
  const std::string format = args.value("format").value_or("csv");
  if (format != "csv" && format != "aem" && format != "oem")
    throw InputError("--format: expected csv, aem or oem, got '" + format + "'");
  if (monte_carlo) {
    if (args.has("telemetry") || args.has("format"))
      throw InputError("--telemetry and --format are for a single simulation, not --monte-carlo");
    return runMonteCarlo(args, mission, goptions, files, out_path);
  }
  std::optional<SynthOptions> synth;
  if (args.has("telemetry")) synth = synthOptionsFromArgs(args);

  PlanningOptions options;
  options.guidance = goptions;
  if (args.has("step")) options.simulation.output_step_s = args.number("step", 0.0, 1e-4, 3600.0);
  const Progress progress = terminalProgress("simulate");
  MissionPlan computed = computeMissionPlan(mission, options, progress);
  if (options.simulation.output_step_s && computed.simulation_error.find("output step") != std::string::npos)
    computed.simulation_error = "option --step: " + computed.simulation_error.substr(computed.simulation_error.find("output step"));
  reportPlan(computed, file, args.has("keep-going"), "simulate");
  const auto& plan = computed.plan;
  const std::vector<RouteSimulation>& sims = computed.simulation;
  if (synth)
    checkOutputRows((plan->routes().back().t1_s - plan->routes().front().t0_s) / synth->period_s,
                    "period-s", "telemetry every " + std::to_string(synth->period_s) + " s");
  // Every file is written complete before any is renamed into place; the main output is last.
  std::string tm_text;
  if (synth) {
    const SimulationTruth truth = simulationTruth(*plan, sims);
    synth->t0_s = truth.t0_s;
    synth->t1_s = truth.t1_s;
    tm_text = telemetryCsvText(synthesizeTelemetry(truth.truth, *synth, missionEpochUtc(mission)));
  }
  std::ostream& out = files.stream(out_path);
  if (format == "csv") {
    writeSimCsv(out, *plan, sims);
  } else {
    out << simCcsdsText(sims, mission, format);
  }
  if (const auto summary = args.value("summary")) files.write(*summary, simSummaryText(sims));
  if (synth) files.write(args.require("telemetry"), tm_text);
  files.commit();
  endProgress();
  return 0;
}

const CommandRegistration kSimulate{Command{
    "simulate", "closed-loop attitude simulation along the guidance (CSV, summary JSON, Monte Carlo)",
    "usage: vizir-cli simulate SCENARIO [--out sim.csv] [--step S] [--route N]\n"
    "                          [--summary summary.json] [--format csv|aem|oem] [--keep-going]\n"
    "                          [--telemetry tm.csv [--period-s P] [--noise-position-m 5]\n"
    "                           [--noise-velocity-m-s 0.05] [--noise-attitude-arcsec 10]\n"
    "                           [--gaps FROM:TO,...] [--seed S] [--sign-flips]]\n"
    "       vizir-cli simulate SCENARIO --monte-carlo N [--seed S] [--shard i/n]\n"
    "                          [--out runs.csv] [--summary percentiles.json] [spreads]\n\n"
    "Simulates the attitude control loop (seed 000: rigid body, wheels or ideal torquer, PD\n"
    "Lyapunov controller, disturbances) along the guidance: one loop from the first route's\n"
    "start to the last route's end through the slews between routes, from\n"
    "simulation.initial_*_error at the start (--route N: that route alone, from its start).\n"
    "Before running, the torque each route's guidance needs is checked\n"
    "against the actuators (and its rate against spacecraft.max_rate_deg_s): a route they can\n"
    "never follow has no answer, like one out of reach. Every route without an answer is listed\n"
    "(file, /routes/N, time) with exit 2 and nothing written; with --keep-going each is a\n"
    "warning and the loop runs through the others (exit 0).\n"
    "sim.csv has the columns of guidance.csv with the simulated attitude (route -1 on slews),\n"
    "then torques, disturbances, wheel momentum, pointing (geodesic distance on the ellipsoid)\n"
    "and IMV errors (README). smear_max_px: the simulated image's smear against the line rates\n"
    "the guidance commands (line_rate_hz, guidance.csv's at the same time). --step S: output every S\n"
    "seconds, a multiple of controller.period_s (default: the period). --summary writes the\n"
    "figures of doc/formats.md beside the analytic bounds and estimates of 000 §3.3-3.5: maxima\n"
    "over the imaging routes (slews excluded), saturated_fraction over the whole simulated time\n"
    "(slews included), and one entry per route and slew.\n"
    "--format aem writes the simulated camera attitude q_cam_from_eci as a CCSDS AEM\n"
    "(INSTRUMENT_1 = the camera, one segment per route; replay it with --scenario, whose mount\n"
    "turns it into the body), --format oem the orbit at the output rows, as `vizir-cli guidance\n"
    "--format` does. --telemetry tm.csv also writes telemetry (the\n"
    "format of doc/formats.md) synthesised from the SIMULATED body attitude (quintic Hermite\n"
    "between the output rows) and the orbit every P seconds (default 1) over the simulated\n"
    "span, with the noise, gaps and seed of `vizir-cli synth-telemetry`.\n\n"
    + monteCarloUsage(),
    runSimulate}};

}  // namespace
}  // namespace vizir::cli
