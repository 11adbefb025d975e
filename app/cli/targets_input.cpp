#include "app/cli/targets_input.hpp"

#include <algorithm>

#include "core/mission/mission_json.hpp"
#include "core/mission/mission_limits.hpp"
#include "core/mission/targets_geojson.hpp"

namespace vizir::cli {

TargetsInput readTargetsInput(const Args& args, RunFiles& files, const std::string& command) {
  if (args.positional().size() != 1)
    throw InputError("usage: vizir-cli " + command +
                     " SCENARIO --targets T.geojson --from T0 --to T1 --out FILE (see --help)");
  TargetsInput in;
  in.scenario_file = args.positional()[0];
  files.input(in.scenario_file);
  const auto targets_file = args.value("targets");
  if (targets_file) files.input(*targets_file);
  in.t0_s = args.number("from", 0.0, 0.0, kMaxRouteStart_s);
  in.t1_s = args.number("to", std::min(in.t0_s + 86400.0, kMaxRouteStart_s), 0.0, kMaxRouteStart_s);
  if (!(in.t1_s > in.t0_s))
    throw InputError("option --to: " + std::to_string(in.t1_s) + " s is not after --from " +
                     std::to_string(in.t0_s) + " s");
  in.mission = loadMission(in.scenario_file);
  in.targets = targets_file ? loadTargetsGeoJson(*targets_file) : in.mission.targets;
  if (in.targets.empty())
    throw InputError(in.scenario_file + ": /targets: no target (give --targets T.geojson or a "
                     "\"targets\" section)");
  return in;
}

}  // namespace vizir::cli
