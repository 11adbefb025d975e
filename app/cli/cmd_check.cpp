// vizir-cli check SCENARIO: validates a scenario file; prints "ok" or every error (exit 2).
#include <iostream>

#include "app/cli/command.hpp"
#include "core/mission/mission_json.hpp"
#include "core/mission/orbit_check.hpp"

namespace vizir::cli {
namespace {

int runCheck(const std::vector<std::string>& argv) {
  const Args args(argv, {}, {});
  if (args.positional().size() != 1)
    throw InputError("usage: vizir-cli check SCENARIO (see vizir-cli check --help)");
  const Mission m = loadMissionWithRoutes(args.positional()[0]);  // throws listing every problem
  // A TLE or ephemeris orbit: the file reads and the orbit exists at every route's start.
  if (auto problems = orbitProblemsAtRoutes(m, args.positional()[0]); !problems.empty())
    throw ScenarioError(std::move(problems));
  std::cout << "ok\n";
  return 0;
}

const CommandRegistration kCheck{Command{
    "check", "validate a scenario file (prints ok, or every error)",
    "usage: vizir-cli check SCENARIO\n\n"
    "Reads SCENARIO (a vizir-scenario/1 JSON file) and checks its syntax, keys, types and\n"
    "values, the work limits of the commands (README, Limits) and that it has a route to guide\n"
    "(as guidance and simulate require); for a tle or ephemeris orbit, that the orbit exists at\n"
    "each route's start (the file reads and covers it; SGP4 still propagates). Prints \"ok\"\n"
    "on stdout and exits 0 when it is valid;\n"
    "otherwise prints every problem found on stderr, one a line as FILE: /json/pointer: what\n"
    "is wrong, and exits 2.\n",
    runCheck}};

}  // namespace
}  // namespace vizir::cli
