// vizir-cli imv-map SCENARIO --law alignment|optimal --grid-deg G --step-deg S --out map.csv
//                   [--array K] [--time T] [--threads N]
#include <cmath>
#include <iostream>

#include "app/cli/command.hpp"
#include "app/cli/progress_printer.hpp"
#include "core/guidance/guidance_environment.hpp"
#include "core/guidance/optimal/imv_map.hpp"
#include "core/io/run_files.hpp"
#include "core/mission/mission_limits.hpp"
#include "core/mission/mission_json.hpp"
#include "core/util/errors.hpp"

namespace vizir::cli {
namespace {

int runImvMap(const std::vector<std::string>& argv) {
  const Args args(argv, {"law", "grid-deg", "step-deg", "out", "array", "time", "threads"}, {});
  if (args.positional().size() != 1)
    throw InputError("usage: vizir-cli imv-map SCENARIO --law alignment|optimal --out map.csv (see --help)");
  const std::string out_path = args.value("out").value_or("map.csv");
  RunFiles files;
  files.input(args.positional()[0]);
  files.output("out", out_path);
  const Mission mission = loadMission(args.positional()[0]);
  ImvMapOptions o;
  const std::string law = args.value("law").value_or("optimal");
  if (law == "alignment") o.law = MapLaw::Alignment;
  else if (law != "optimal") throw InputError("--law " + law + ": expected alignment or optimal");
  o.grid_deg = args.number("grid-deg", 70.0, 1e-6, 89.0);
  o.step_deg = args.number("step-deg", 1.0, 1e-3, 89.0);
  o.reference_array = args.integer("array", 0, 0, 1 << 20);
  o.t_s = args.number("time", 0.0, 0.0, 1e9);
  o.threads = args.integer("threads", 0, 0, 256);
  const double side = 2.0 * std::floor(o.grid_deg / o.step_deg) + 1.0;
  if (side * side > kMaxImvMapPoints)
    throw InputError("option --step-deg: a grid of +-" + std::to_string(o.grid_deg) + " deg in steps of " +
                     std::to_string(o.step_deg) + " deg has " + std::to_string(static_cast<long long>(side)) +
                     " samples a side, beyond the limit of " +
                     std::to_string(static_cast<long long>(std::sqrt(kMaxImvMapPoints))) + " (README, Limits)");
  const GuidanceEnvironment env(mission, std::max(0.0, o.t_s - 10.0), o.t_s + 10.0);
  const auto rows = computeImvMap(env, o, terminalProgress("imv-map"));
  std::ostream& out = files.stream(out_path);
  writeCsvHeader(out, imvMapColumns());
  for (const ImvMapRow& r : rows) writeCsvRow(out, imvMapCsvRow(r));
  files.commit();
  endProgress();
  return 0;
}

const CommandRegistration kImvMap{Command{
    "imv-map", "residual IMV and optimal yaw over a pitch/roll grid (002 figs 5.1-5.10, CSV)",
    "usage: vizir-cli imv-map SCENARIO [--law alignment|optimal] [--grid-deg G] [--step-deg S]\n"
    "                 [--out map.csv] [--array K] [--time T] [--threads N]\n\n"
    "At time T (s from the epoch, default 0) points the boresight at every pitch alpha and roll\n"
    "beta (program angles relative to the orbital frame, 002 eq 3.2) of the grid -G..+G deg in\n"
    "steps of S (defaults 70 and 1), and for reference array K (default 0) computes the law's\n"
    "residual image motion at the array's edges (z - lambda: left, z + lambda: right):\n"
    "  alignment  yaw of the exact eq 3.22, rate of eq 4.5 solved exactly (figs 5.1, 5.2)\n"
    "  optimal    the exact optimum of eq 5.1: least-squares rate and optimal yaw (figs 5.7-5.10)\n"
    "One row per grid point, pitch-major. Columns:\n"
    "  pitch_deg, roll_deg      the grid point\n"
    "  valid                    1, or 0 where a sight misses the Earth (then the next 5 are empty)\n"
    "  yaw_deg                  the law's yaw (program psi)\n"
    "  long_left_mm_s, long_right_mm_s    Vx - V* at the edges\n"
    "  trans_left_mm_s, trans_right_mm_s  Vz at the edges\n"
    "  psi_bar0_deg, psi_bar1_deg, psi_bar2_deg  central-array roots, eqs 5.24, 5.23 (figs 5.3-5.5)\n"
    "  psi_opt0_deg, psi_opt1_deg, psi_opt2_deg  with the off-centre corrections, eqs 5.25-5.30\n"
    "                           (psi_1,2 empty where eq 5.23 has no real root)\n"
    "  psi_exact_deg            the exact optimal yaw\n"
    "  zone                     fig 5.6's choice: 0, 1 or 2 for psi_opt0, psi_opt1, psi_opt2\n"
    "  root                     the root the exact optimum was refined from\n"
    "Rows are computed by N threads (default: all cores). Bad options: exit status 2.\n",
    runImvMap}};

}  // namespace
}  // namespace vizir::cli
