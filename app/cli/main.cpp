// vizir-cli SUBCOMMAND SCENARIO [options]. Exit status: 0 done, 2 bad input, 1 internal failure
// (app/cli/command.hpp runCli).
#include <string>
#include <vector>

#include "app/cli/command.hpp"

int main(int argc, char** argv) { return vizir::cli::runCli(std::vector<std::string>(argv + 1, argv + argc)); }
