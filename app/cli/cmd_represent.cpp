// vizir-cli represent SCENARIO --interval-s T --out fit.json [--route N]
#include <cmath>
#include <cstdio>
#include <iostream>

#include "app/cli/command.hpp"
#include "app/cli/plan_report.hpp"
#include "app/cli/progress_printer.hpp"
#include "core/earth/constants.hpp"
#include "core/guidance/guidance_plan.hpp"
#include "core/guidance/guidance_representation.hpp"
#include "core/io/run_files.hpp"
#include "core/mission/mission_json.hpp"
#include "core/mission/mission_limits.hpp"

namespace vizir::cli {
namespace {

int runRepresent(const std::vector<std::string>& argv) {
  const Args args(argv, {"out", "interval-s", "route"}, {});
  if (args.positional().size() != 1)
    throw InputError("usage: vizir-cli represent SCENARIO --interval-s T --out fit.json (see --help)");
  const double interval = args.number("interval-s", 10.0, 1e-2, 86400.0);
  const std::string out_path = args.value("out").value_or("fit.json");
  RunFiles files;
  files.input(args.positional()[0]);
  files.output("out", out_path);
  const Mission mission = loadMissionWithRoutes(args.positional()[0]);
  GuidanceOptions options;
  options.only_route = args.optionalInteger("route", 0, 1 << 20);
  const auto plan = computePlanOf(mission, args.positional()[0], options, terminalProgress("represent"));
  double intervals = 0.0;
  for (const RouteGuidance& r : plan->routes())
    if (r.route_index >= 0) intervals += std::ceil((r.t1_s - r.t0_s) / interval);
  if (intervals > kMaxFitIntervals)
    throw InputError("option --interval-s: " + std::to_string(static_cast<long long>(intervals)) +
                     " intervals of " + std::to_string(interval) + " s, beyond the limit of " +
                     std::to_string(static_cast<long long>(kMaxFitIntervals)) + " (README, Limits)");
  const auto routes = representGuidance(*plan, interval);
  files.write(out_path, representationJson(routes, interval));
  files.commit();
  endProgress();
  for (const RouteRepresentation& r : routes)
    std::printf("route %d: %zu intervals, max angle error %.3g arcsec, max rate error %.3g deg/s\n",
                r.route_index, r.intervals.size(), r.max_angle_error_rad * kRadToDeg * 3600.0,
                r.max_rate_error_rad_s * kRadToDeg);
  return 0;
}

const CommandRegistration kRepresent{Command{
    "represent", "fits each route's guidance with 7th-order MRP polynomials (JSON)",
    "usage: vizir-cli represent SCENARIO [--interval-s T] [--out fit.json] [--route N]\n\n"
    "Computes the guidance, then represents each route's inertial attitude\n"
    "Lambda = q_eci_from_cam by one 7th-order vector polynomial in the modified Rodrigues\n"
    "parameters per interval of T seconds (default 10; 001 eqs 4-9), glued smoothly, and\n"
    "writes the coefficients and, per route, max_angle_error_arcsec and max_rate_error_deg_s\n"
    "(001's error quaternion, sampled every 0.01 s). Slews are not represented.\n",
    runRepresent}};

}  // namespace
}  // namespace vizir::cli
