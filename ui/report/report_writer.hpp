// A mission report a reviewer reads without the application: DIR/report.html (its pictures
// beside it in DIR) and DIR/report.pdf (Qt's own PDF writer, the same document). The mission and
// its parameters; the routes' table (core/planning/route_figures: kind, law, start, duration,
// off-nadir range, worst smear, verdict); for each computed route its map (the window's painter),
// a 3D frame at its middle (the renderer of `vizir-cli render`), the Plots dock's charts (program
// angles, rates, IMV residuals, closed-loop errors against the 000 §3.3 bounds) and the IMV map
// at its middle (the IMV maps dock's canvas); Monte Carlo percentiles when asked; every message
// of what was refused or warned. Drawn on the GUI thread (widgets); the physics is the
// computation's. Every file is written through core/io/run_files (all or nothing).
#pragma once

#include <cstdint>
#include <string>

#include "core/util/progress.hpp"
#include "ui/worker/guidance_worker.hpp"

namespace vizir::ui {

struct ReportOptions {
  long monte_carlo_runs = 0;  ///< 0: no Monte Carlo section
  std::uint64_t seed = 1;
  int picture_width = 960;    ///< map, 3D frame and plots
};

/// Writes the report of `result` (the computation of `mission_path`) into `dir` (created when
/// missing). Throws InputError (nothing to report: the mission has no computation; DIR not
/// usable) and Cancelled.
void writeReport(const ComputeResultPtr& result, const std::string& mission_path, const std::string& dir,
                 const ReportOptions& options, const Progress& progress = {});

}  // namespace vizir::ui
