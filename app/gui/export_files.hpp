// `vizir MISSION --export DIR`: the window's own computation (ComputeResult::computation, what
// the worker computed) written as DIR/guidance.csv (every 0.1 s, `vizir-cli guidance`'s default),
// DIR/sim.csv (the window's simulation step, kSimOutputStep_s rounded to the control period) and
// DIR/summary.json: the same bytes as `vizir-cli guidance --out` and `vizir-cli simulate --step
// 0.5 --summary` (with --keep-going when a route has no answer: it is warned about on stderr).
#pragma once

#include <QString>

#include "ui/worker/guidance_worker.hpp"

namespace vizir::gui {

/// Exit status: 0 written; 2 (message on stderr) when nothing can be written.
int exportComputation(const vizir::ui::ComputeResultPtr& result, const QString& mission_path,
                      const QString& dir);

/// `vizir M.json --report DIR [--monte-carlo N] [--seed S]`: ui/report/report_writer's report
/// of the window's computation; progress on stderr. Exit status 0, 2 (bad input), 1.
int exportReport(const vizir::ui::ComputeResultPtr& result, const QString& mission_path, const QString& dir,
                 long monte_carlo_runs, unsigned long long seed);

}  // namespace vizir::gui
