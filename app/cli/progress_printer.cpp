#include "app/cli/progress_printer.hpp"

#include <cstdio>

#include "app/cli/command.hpp"

namespace vizir::cli {

Progress terminalProgress(const std::string& command) {
  Progress p;
  if (!stderrIsTerminal()) return p;
  p.report = [command](double fraction, const std::string& stage) {
    std::fprintf(stderr, "\r%s: %3.0f%% %-50.50s", command.c_str(), 100.0 * fraction, stage.c_str());
    std::fflush(stderr);
  };
  return p;
}

void endProgress() {
  if (stderrIsTerminal()) std::fprintf(stderr, "\n");
}

}  // namespace vizir::cli
