// A day's plan from targets (`vizir-cli plan` and the Targets dock's Plan): one route
// per target that can be fitted, added to the scenario's routes.
//  1. The opportunities of every target (opportunities.hpp); only windows whose route's
//     guidance predicts a smear within 0.5 px (verdict ok) are candidates.
//  2. Targets in order of priority (larger first), then of their earliest candidate window; each
//     target gets the earliest of its candidate windows whose route the mission's guidance
//     accepts together with the routes already chosen (GuidancePlan::computeEach: no overlap,
//     every slew between consecutive routes within the torque and rate limits, the slew planner
//     of core/guidance/slew.hpp deciding), and whose computed span stays in the window.
//  3. The whole mission passes one closed loop (computeMissionPlan with the simulation): a
//     chosen route whose stretch (or the slew into it) saturates the actuators, or whose
//     simulated smear exceeds 0.5 px, is taken out (the lowest priority first when both ends of
//     a slew are new) and the loop is run again.
// What cannot be planned is listed with the reason.
#pragma once

#include <string>
#include <vector>

#include "core/mission/mission.hpp"
#include "core/opportunity/opportunities.hpp"
#include "core/planning/mission_plan.hpp"
#include "core/util/progress.hpp"

namespace vizir {

struct UnplannedTarget {
  int target = 0;
  std::string reason;  ///< in a user's words
};

struct TargetPlan {
  /// The scenario with the targets (as given) and its routes followed by the planned ones in
  /// time order.
  Mission mission;
  std::vector<int> route_targets;  ///< for each planned route (after the scenario's), its target
  std::vector<UnplannedTarget> unplanned;
  std::vector<Opportunity> opportunities;
  MissionPlan computed;  ///< the final plan's guidance and closed loop
};

TargetPlan planTargets(const Mission& mission, const std::vector<TargetSpec>& targets, double t0_s,
                       double t1_s, const Progress& progress = {});

}  // namespace vizir
