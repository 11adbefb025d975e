// vizir-cli SUBCOMMAND SCENARIO [options]. Exit status: 0 done, 2 bad input, 1 internal failure.
#include <exception>
#include <iostream>

#include "app/cli/command.hpp"
#include "core/util/errors.hpp"

namespace {

void printHelp(std::ostream& os) {
  os << "usage: vizir-cli SUBCOMMAND SCENARIO [options]\n"
        "       vizir-cli SUBCOMMAND --help\n\n"
        "Headless batch tool of Vizir, attitude guidance for scanning Earth-observation "
        "satellites.\n\nsubcommands:\n";
  for (const auto& [name, c] : vizir::cli::commandRegistry())
    os << "  " << name << std::string(name.size() < 12 ? 12 - name.size() : 1, ' ') << c.summary
       << "\n";
  os << "\nexit status: 0 done, 2 bad input (message on stderr, nothing half written), "
        "1 internal failure\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    printHelp(std::cout);
    return args.empty() ? 2 : 0;
  }
  auto& reg = vizir::cli::commandRegistry();
  auto it = reg.find(args[0]);
  if (it == reg.end()) {
    std::cerr << "vizir-cli: unknown subcommand '" << args[0] << "'\n";
    printHelp(std::cerr);
    return 2;
  }
  std::vector<std::string> rest(args.begin() + 1, args.end());
  for (const auto& a : rest)
    if (a == "--help" || a == "-h") {
      std::cout << it->second.usage;
      return 0;
    }
  try {
    return it->second.run(rest);
  } catch (const vizir::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vizir-cli " << args[0] << ": internal failure: " << e.what() << "\n";
    return 1;
  }
}
