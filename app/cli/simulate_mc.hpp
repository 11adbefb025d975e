// `vizir-cli simulate --monte-carlo N`: options, help text and the run (core/simulation/
// monte_carlo.hpp), kept apart from the single-run command.
#pragma once

#include <set>
#include <string>

#include "app/cli/command.hpp"
#include "core/guidance/guidance_plan.hpp"
#include "core/io/run_files.hpp"
#include "core/mission/mission.hpp"

namespace vizir::cli {

/// Every value option of `simulate`, Monte Carlo ones included.
std::set<std::string> simulateValueOptions();
std::string monteCarloUsage();
/// The study; writes `out_path` (and --summary when given), both declared in `files`.
int runMonteCarlo(const Args& args, const Mission& mission, const GuidanceOptions& goptions,
                  RunFiles& files, const std::string& out_path);

}  // namespace vizir::cli
