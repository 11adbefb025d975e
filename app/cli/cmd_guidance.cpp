// vizir-cli guidance SCENARIO --out guidance.csv [--step S] [--route N]
#include <iostream>

#include "app/cli/command.hpp"
#include "app/cli/plan_report.hpp"
#include "app/cli/progress_printer.hpp"
#include "core/guidance/guidance_csv.hpp"
#include "core/guidance/guidance_plan.hpp"
#include "core/io/run_files.hpp"
#include "core/mission/mission_json.hpp"
#include "core/planning/plan_output.hpp"
#include "core/telemetry/aem.hpp"
#include "core/telemetry/oem.hpp"
#include "app/cli/telemetry_input.hpp"

namespace vizir::cli {
namespace {

/// The guidance as a CCSDS AEM (q_cam_from_eci, REF_FRAME_B = INSTRUMENT_1 = the camera, one
/// segment per route) or OEM (the orbit at the same output times).
std::string ccsdsText(const GuidancePlan& plan, const Mission& mission, double step,
                      const std::string& format) {
  const JulianDate2 epoch = missionEpochUtc(mission);
  if (format == "aem") {
    std::vector<std::vector<AemAttitude>> segments;
    for (const RouteGuidance& route : plan.routes()) {
      segments.emplace_back();
      for (double t : outputTimes(route.t0_s, route.t1_s, step))
        segments.back().push_back({t, plan.sample(route, t).q_cam_from_eci});
    }
    return aemText(segments, epoch, "VIZIR", "INSTRUMENT_1",
                   "vizir guidance: INSTRUMENT_1 is the camera frame (+Z boresight, +X along the "
                   "detector columns), the attitude q_cam_from_eci; one segment per route");
  }
  std::vector<OemState> states;
  for (const RouteGuidance& route : plan.routes())
    for (double t : outputTimes(route.t0_s, route.t1_s, step))
      if (states.empty() || t > states.back().t_s) states.push_back({t, plan.sample(route, t).eci});
  return oemText(states, epoch, "VIZIR");
}

int runGuidance(const std::vector<std::string>& argv) {
  const Args args(argv, {"out", "step", "route", "format"}, {"keep-going"});
  if (args.positional().size() != 1)
    throw InputError("usage: vizir-cli guidance SCENARIO --out guidance.csv (see --help)");
  const std::string file = args.positional()[0];
  const double step = args.number("step", kDefaultGuidanceStep_s, 1e-4, 3600.0);
  const std::string out_path = args.value("out").value_or("guidance.csv");
  RunFiles files;
  files.input(file);
  files.output("out", out_path);
  const Mission mission = loadMissionWithRoutes(file);
  PlanningOptions options;
  options.guidance.only_route = args.optionalInteger("route", 0, 1 << 20);
  options.simulate = false;
  const std::string format = args.value("format").value_or("csv");
  if (format != "csv" && format != "aem" && format != "oem")
    throw InputError("--format: expected csv, aem or oem, got '" + format + "'");
  const Progress progress = terminalProgress("guidance");
  const MissionPlan computed = computeMissionPlan(mission, options, progress);
  reportPlan(computed, file, args.has("keep-going"), "guidance");
  const auto& plan = computed.plan;
  double rows = 0.0;
  for (const RouteGuidance& route : plan->routes()) rows += (route.t1_s - route.t0_s) / step + 1.0;
  checkOutputRows(rows, "step", "the guidance every " + std::to_string(step) + " s");
  std::ostream& out = files.stream(out_path);
  if (format != "csv") {
    out << ccsdsText(*plan, mission, step, format);
  } else {
    writeCsvHeader(out, guidanceCsvColumns());
    for (const RouteGuidance& route : plan->routes())
      for (double t : outputTimes(route.t0_s, route.t1_s, step))
        writeCsvRow(out, guidanceCsvRow(plan->sample(route, t), plan->environment().camera()));
  }
  files.commit();
  endProgress();
  return 0;
}

const CommandRegistration kGuidance{Command{
    "guidance", "guidance laws for every route: attitude, rate, acceleration (CSV)",
    "usage: vizir-cli guidance SCENARIO [--out guidance.csv] [--step S] [--route N]\n"
    "                          [--format csv|aem|oem] [--keep-going]\n\n"
    "Computes each route's guidance law (track: zero_pitch, alignment, optimal; orthodromic:\n"
    "route_following, optimal; curve,\n"
    "area, stereo: route_following) and the slews between consecutive routes, legs, strips\n"
    "and looks (rows with route = -1), and writes one row every S seconds (default 0.1) of\n"
    "each stretch in time order, with the columns of doc/formats.md (t_s, route, r/v ECEF, q_cam_from_ecef,\n"
    "q_cam_from_eci, w_cam_eci, eps_cam_eci, target lat/lon/h) followed by ours (README).\n"
    "Routes may be listed in any order: the `route` column is the file's index, the rows follow\n"
    "the start times; routes overlapping in time are refused naming both.\n"
    "--route N computes route N only. A route without an answer (out of reach, sight line off\n"
    "the Earth, a torque or rate the actuators cannot give) is reported with the file, /routes/N\n"
    "and its time; every such route is listed, exit status 2, and no file is written. With\n"
    "--keep-going each is a warning on stderr instead and every other route is written (exit 0).\n"
    "A curve route bending beyond 000 eq 12's estimate is a warning, not a refusal.\n"
    "--format aem writes the camera attitude q_cam_from_eci as a CCSDS AEM (REF_FRAME_A GCRF,\n"
    "REF_FRAME_B INSTRUMENT_1 = the camera, A2B, one segment per route; `vizir-cli replay\n"
    "--scenario M.json` reads it back as the body through camera.mount_quat_cam_from_body);\n"
    "--format oem writes the orbit at the same times as a CCSDS OEM (GCRF, km, km/s), both\n"
    "with UTC epochs.\n",
    runGuidance}};

}  // namespace
}  // namespace vizir::cli
