// vizir-cli report SCENARIO --out DIR [--monte-carlo N] [--seed S]
// The report draws with the window's own widgets (its Plots dock, map and IMV map canvas: one
// picture for the window and the report), which vizir-cli does not link: it runs the `vizir`
// program beside it in batch (`vizir SCENARIO --report DIR`, headless on the osmesa platform when
// there is no display) and returns its exit status.
#include <cstdlib>
#include <filesystem>
#include <sys/wait.h>
#include <unistd.h>

#include "app/cli/command.hpp"
#include "core/util/errors.hpp"

namespace vizir::cli {
namespace {

namespace fs = std::filesystem;

int runReport(const std::vector<std::string>& argv) {
  const Args args(argv, {"out", "monte-carlo", "seed"}, {});
  if (args.positional().size() != 1)
    throw InputError("usage: vizir-cli report SCENARIO --out DIR [--monte-carlo N] [--seed S] (see --help)");
  const std::string out = args.require("out");
  if (out.empty()) throw InputError("option --out: the folder name is empty");
  const int runs = args.integer("monte-carlo", 0, 0, 1000000);
  const std::string seed = args.value("seed").value_or("1");
  if (seed.empty() || seed.find_first_not_of("0123456789") != std::string::npos)
    throw InputError("option --seed: '" + seed + "' is not a whole number >= 0");
  std::error_code ec;
  const fs::path gui = fs::read_symlink("/proc/self/exe", ec).parent_path() / "vizir";
  if (ec || !fs::exists(gui))
    throw InputError("report: the `vizir` program is not beside vizir-cli (" + gui.string() +
                     "): the report needs the GUI build (scripts/setup.sh without --no-gui)");
  std::vector<std::string> cmd{gui.string(), args.positional()[0], "--report", out,
                               "--monte-carlo", std::to_string(runs), "--seed", seed};
  std::vector<char*> c_argv;
  for (std::string& a : cmd) c_argv.push_back(a.data());
  c_argv.push_back(nullptr);
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("report: cannot start " + gui.string());
  if (pid == 0) {
    ::execv(c_argv[0], c_argv.data());
    std::_Exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status) == 127 ? 1 : WEXITSTATUS(status);
  return 1;  // the report program was killed
}

const CommandRegistration kReport{Command{
    "report", "a mission report a reviewer reads without the application (HTML and PDF)",
    "usage: vizir-cli report SCENARIO --out DIR [--monte-carlo N] [--seed S]\n\n"
    "Computes the mission as the window does (the guidance and closed loop of `guidance` and\n"
    "`simulate`) and writes DIR/report.html with its pictures beside it (DIR/routeN_*.png) and\n"
    "DIR/report.pdf (the same document): the routes' table (kind, law, start, duration,\n"
    "off-nadir range, worst smear of the guidance and of the closed loop, verdict), what was\n"
    "refused or warned, and for each route its map, a 3D frame at its middle, the Plots dock's\n"
    "charts (program angles, rates, accelerations, IMV residuals, torques, closed-loop errors\n"
    "against the 000 §3.3 bounds) and the IMV map at its middle; the mission's parameters;\n"
    "with --monte-carlo N the percentiles of N runs from seed S (simulate --monte-carlo's\n"
    "spreads). Progress on stderr. All files appear together or none. Runs the `vizir` program\n"
    "beside vizir-cli (headless: no display or GPU needed).\n",
    runReport}};

}  // namespace
}  // namespace vizir::cli
