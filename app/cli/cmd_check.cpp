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
  loadMission(args.positional()[0]);  // throws ScenarioError listing every problem
  std::cout << "ok\n";
  return 0;
}

const CommandRegistration kCheck{Command{
    "check", "validate a scenario file (prints ok, or every error)",
    "usage: vizir-cli check SCENARIO\n\n"
    "Reads SCENARIO (a vizir-scenario/1 JSON file) and checks its syntax, keys, types and\n"
    "values. Prints \"ok\" on stdout and exits 0 when it is valid; otherwise prints every\n"
    "problem found on stderr, one a line as FILE: /json/pointer: what is wrong, and exits 2.\n",
    runCheck}};

}  // namespace
}  // namespace vizir::cli
