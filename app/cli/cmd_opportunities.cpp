// vizir-cli opportunities SCENARIO --targets T.geojson --from T0 --to T1 --out windows.csv
#include "app/cli/command.hpp"
#include "app/cli/progress_printer.hpp"
#include "app/cli/targets_input.hpp"
#include "core/opportunity/opportunities.hpp"

namespace vizir::cli {
namespace {

int runOpportunities(const std::vector<std::string>& argv) {
  const Args args(argv, {"targets", "from", "to", "out"}, {});
  RunFiles files;
  const TargetsInput in = readTargetsInput(args, files, "opportunities");
  const std::string out_path = args.value("out").value_or("windows.csv");
  files.output("out", out_path);
  const std::vector<Opportunity> found =
      computeOpportunities(in.mission, in.targets, in.t0_s, in.t1_s, {}, terminalProgress("opportunities"));
  writeOpportunitiesCsv(files.stream(out_path), in.mission, in.targets, found);
  files.commit();
  endProgress();
  return 0;
}

const CommandRegistration kOpportunities{Command{
    "opportunities", "when each target can be imaged: windows, the route's smear, a verdict (CSV)",
    "usage: vizir-cli opportunities SCENARIO [--targets T.geojson] [--from T0] [--to T1]\n"
    "                               [--out windows.csv]\n\n"
    "Every window in [T0, T1] (seconds from the epoch; default 0 and T0 + 86400) in which a\n"
    "target can be imaged: each of its points (an area: every vertex of its polygon) above its\n"
    "horizon and within spacecraft.max_off_nadir_deg of nadir, and the Sun at least\n"
    "imaging.min_sun_elevation_deg (default 10) above it. The targets are T.geojson's (Point and\n"
    "Polygon features with properties name and optional priority), else the scenario's\n"
    "\"targets\" section. Window edges are found to 0.01 s by bisection from each pass's\n"
    "closest approach (README: Targets, opportunities and a day's plan).\n"
    "Columns: target, start_s, end_s, start_utc, end_utc, min_off_nadir_deg, t_min_off_nadir_s,\n"
    "sun_elevation_deg (the centre's, at the window's middle), law, smear_px (guidance.csv's\n"
    "smear_max_px at the middle of the route the plan would fly there), verdict (ok, smear over\n"
    "0.5 px, too curved, no answer), route_start_s, route_end_s, note (why, in words).\n",
    runOpportunities}};

}  // namespace
}  // namespace vizir::cli
