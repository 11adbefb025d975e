// The files of a computed mission, one writer for `vizir-cli guidance` / `simulate` and the
// window's `vizir M.json --export DIR` (so they are the same bytes): guidance.csv sampled from the
// plan every step, sim.csv from the simulated rows, summary.json from the per-stretch figures.
#pragma once

#include <ostream>
#include <string>

#include "core/planning/mission_plan.hpp"

namespace vizir {

/// guidance.csv (doc/formats.md §4.2): every stretch of the plan in time order, rows every step_s.
void writeGuidanceCsv(std::ostream& out, const GuidancePlan& plan, double step_s);

/// sim.csv: every simulated row of every stretch.
void writeSimCsv(std::ostream& out, const GuidancePlan& plan, const std::vector<RouteSimulation>& sims);

/// summary.json's text (2-space indent, final newline).
std::string simSummaryText(const std::vector<RouteSimulation>& sims);

/// The default output step of `vizir-cli guidance --step`.
constexpr double kDefaultGuidanceStep_s = 0.1;

/// DIR/guidance.csv (every guidance_step_s), DIR/sim.csv and DIR/summary.json of a computed and
/// simulated plan, each written to a temporary name and renamed at the end (core/io). InputError
/// when the plan has nothing to write (no route with an answer, or no simulation).
void writeMissionFiles(const MissionPlan& computed, const std::string& dir, double guidance_step_s);

}  // namespace vizir
