// vizir-cli check SCENARIO: validates a scenario file; prints "ok" or every error (exit 2).
#include <iostream>

#include "app/cli/command.hpp"
#include "core/mission/mission_json.hpp"

namespace vizir::cli {
namespace {

int runCheck(const std::vector<std::string>& argv) {
  const Args args(argv, {}, {});
  if (args.positional().size() != 1)
    throw InputError("usage: vizir-cli check SCENARIO (see vizir-cli check --help)");
  loadMissionWithRoutes(args.positional()[0]);  // throws ScenarioError listing every problem
  std::cout << "ok\n";
  return 0;
}

const CommandRegistration kCheck{Command{
    "check", "validate a scenario file (prints ok, or every error)",
    "usage: vizir-cli check SCENARIO\n\n"
    "Reads SCENARIO (a vizir-scenario/1 JSON file) and checks its syntax, keys, types and\n"
    "values, the work limits of the commands (README, Limits) and that it has a route to guide\n"
    "(as guidance and simulate require). Prints \"ok\" on stdout and exits 0 when it is valid;\n"
    "otherwise prints every problem found on stderr, one a line as FILE: /json/pointer: what\n"
    "is wrong, and exits 2.\n",
    runCheck}};

}  // namespace
}  // namespace vizir::cli
