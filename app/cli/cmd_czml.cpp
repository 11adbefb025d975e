// vizir-cli czml SCENARIO --out F.czml [--format czml|kml] [--route N] [--keep-going]
#include <filesystem>

#include "app/cli/command.hpp"
#include "app/cli/plan_report.hpp"
#include "app/cli/progress_printer.hpp"
#include "core/interchange/czml.hpp"
#include "core/interchange/kml.hpp"
#include "core/io/run_files.hpp"
#include "core/mission/mission_json.hpp"
#include "core/util/errors.hpp"

namespace vizir::cli {
namespace {

int runCzml(const std::vector<std::string>& argv) {
  const Args args(argv, {"out", "format", "route"}, {"keep-going"});
  if (args.positional().size() != 1)
    throw InputError("usage: vizir-cli czml SCENARIO --out F.czml [--format czml|kml] (see --help)");
  const std::string file = args.positional()[0];
  const std::string format = args.value("format").value_or("czml");
  if (format != "czml" && format != "kml")
    throw InputError("--format: expected czml or kml, got '" + format + "'");
  const std::string out_path = args.value("out").value_or("mission." + format);
  RunFiles files;
  files.input(file);
  files.output("out", out_path);
  const Mission mission = loadMissionWithRoutes(file);
  PlanningOptions options;
  options.guidance.only_route = args.optionalInteger("route", 0, 1 << 20);
  options.simulate = false;
  const MissionPlan computed = computeMissionPlan(mission, options, terminalProgress(format));
  reportPlan(computed, file, args.has("keep-going"), format);
  const MissionScene scene =
      gatherMissionScene(mission, computed, std::filesystem::path(file).stem().string());
  files.write(out_path, format == "czml" ? czmlDocument(scene) : kmlDocument(scene));
  files.commit();
  endProgress();
  return 0;
}

const CommandRegistration kCzml{Command{
    "czml", "the mission as a CZML scene for CesiumJS (or KML for Google Earth / QGIS)",
    "usage: vizir-cli czml SCENARIO [--out F.czml] [--format czml|kml] [--route N] [--keep-going]\n\n"
    "Computes the guidance (as `guidance` does; the same refusals and --keep-going) and writes\n"
    "the scene: CZML (default): a document packet whose clock spans the routes and slews; the\n"
    "satellite with INERTIAL Cartesian positions (m, every 10 s, Lagrange degree 5) and its body\n"
    "orientation (unitQuaternion [X, Y, Z, W], body to Earth-fixed axes, every 1 s of the\n"
    "guidance, through camera.mount_quat_cam_from_body) and its orbit path; the ground track;\n"
    "each route's boresight trace (polyline) and swath (polygons of 10 s, coloured by the smear\n"
    "verdict: green pass <= 0.3 px, amber marginal <= 0.5 px, red fail) that stay once imaged;\n"
    "the slews (dashed sub-satellite track). --format kml: the same as KML 2.2 (the satellite a\n"
    "gx:Track at its altitude; every feature with its TimeSpan).\n",
    runCzml}};

}  // namespace
}  // namespace vizir::cli
