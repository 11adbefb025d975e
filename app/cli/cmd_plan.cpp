// vizir-cli plan SCENARIO --targets T.geojson --from T0 --to T1 --out planned.json
#include <algorithm>
#include <iostream>

#include "app/cli/command.hpp"
#include "app/cli/progress_printer.hpp"
#include "app/cli/targets_input.hpp"
#include "core/io/csv_writer.hpp"
#include "core/mission/mission_json.hpp"
#include "core/opportunity/target_plan.hpp"

namespace vizir::cli {
namespace {

int runPlan(const std::vector<std::string>& argv) {
  const Args args(argv, {"targets", "from", "to", "out", "unplanned"}, {});
  RunFiles files;
  const TargetsInput in = readTargetsInput(args, files, "plan");
  const std::string out_path = args.value("out").value_or("planned.json");
  files.output("out", out_path);
  const auto unplanned_path = args.value("unplanned");
  if (unplanned_path) files.output("unplanned", *unplanned_path);
  const TargetPlan plan = planTargets(in.mission, in.targets, in.t0_s, in.t1_s, terminalProgress("plan"));
  endProgress();
  const std::string source = args.value("targets").value_or(in.scenario_file);
  for (const UnplannedTarget& u : plan.unplanned)
    std::cerr << source << ": target '" << in.targets[u.target].name << "' not planned: " << u.reason << "\n";
  files.write(out_path, missionTextAt(plan.mission, out_path));  // its ephemeris file still found
  if (unplanned_path) {
    std::ostream& out = files.stream(*unplanned_path);
    writeCsvHeader(out, {"target", "priority", "reason"});
    CsvRow row;
    for (const UnplannedTarget& u : plan.unplanned) {
      row.clear();
      row.addText(in.targets[u.target].name).add(in.targets[u.target].priority).addText(u.reason);
      writeCsvRow(out, row);
    }
  }
  files.commit();
  std::cerr << "plan: " << plan.route_targets.size() << " of " << in.targets.size()
            << " targets planned";
  if (!plan.route_targets.empty()) {
    // The closed loop over the whole plan: saturation anywhere, the smear of the planned routes.
    const int n_base = static_cast<int>(in.mission.routes.size());
    double smear = 0.0, saturated = 0.0;
    for (const RouteSimulation& rs : plan.computed.simulation) {
      if (rs.route_index >= n_base) smear = std::max(smear, rs.figures.max_smear_px);
      saturated = std::max(saturated, rs.figures.saturated_fraction);
    }
    std::cerr << "; closed loop: largest smear " << smear << " px on the planned routes, saturated "
              << saturated * 100.0 << " %";
  }
  std::cerr << "\n";
  return 0;
}

const CommandRegistration kPlan{Command{
    "plan", "a day's plan from targets: one route per target that fits (a scenario file)",
    "usage: vizir-cli plan SCENARIO [--targets T.geojson] [--from T0] [--to T1]\n"
    "                      [--out planned.json] [--unplanned unplanned.csv]\n\n"
    "Writes the scenario with one route added per target it can fit in [T0, T1] (seconds from\n"
    "the epoch; default 0 and T0 + 86400): a point target gets an orthodromic route of\n"
    "imaging.strip_length_km (default 20) centred on it along the ground track, an area target an\n"
    "area route (strips). Targets are taken by priority (larger first), then earliest window;\n"
    "each gets its earliest window (as `opportunities` finds them, verdict ok) whose route the\n"
    "guidance accepts with those chosen before (no overlap, every slew within the torque and rate\n"
    "limits). The whole plan then runs one closed loop: a route whose stretch or slew saturates the\n"
    "actuators, or whose simulated smear exceeds 0.5 px, is taken out and the loop run again.\n"
    "Every target not planned is listed on stderr with the reason (and in --unplanned as CSV:\n"
    "target, priority, reason). The targets are written into the result's \"targets\" section.\n",
    runPlan}};

}  // namespace
}  // namespace vizir::cli
