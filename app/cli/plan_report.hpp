// What `guidance` and `simulate` say about a computed mission (core/planning/mission_plan.hpp):
// warnings always (on stderr, "FILE: /routes/N ..."); routes without an answer either refuse the
// run, every one listed (InputError: exit 2, nothing written), or with --keep-going are warned
// about and left out.
#pragma once

#include <string>

#include <memory>

#include "core/guidance/guidance_plan.hpp"
#include "core/planning/mission_plan.hpp"
#include "core/util/progress.hpp"

namespace vizir::cli {

/// Throws InputError (each message prefixed with `file`) when a route has no answer and not
/// keep_going, when nothing has an answer, or when the simulation could not run.
void reportPlan(const MissionPlan& plan, const std::string& file, bool keep_going,
                const std::string& command);

/// GuidancePlan::compute for the commands that need every route (represent, render,
/// synth-telemetry, Monte Carlo): a route without an answer is refused as by `guidance`, each
/// line of the message prefixed with `file` (the same error kind).
std::shared_ptr<const GuidancePlan> computePlanOf(const Mission& mission, const std::string& file,
                                                  const GuidanceOptions& options, const Progress& progress);

}  // namespace vizir::cli
