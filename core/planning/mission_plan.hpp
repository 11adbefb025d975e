// One computation of a mission for the command line and the window alike: the plan
// once (GuidancePlan::computeEach: every route stands alone, in time order whatever the file's
// order, each of its stretches checked against what the actuators can follow), then the closed
// loop once through the whole plan (simulatePlan, as `vizir-cli simulate`), and for each route of
// the file its stretches in the plan, its warnings, or why it has no answer.
//
// What refuses a route is what the spacecraft cannot do: the torque the reference needs
// (M_req = J_c eps + w x J_c w, 000 eq 7 with no error) beyond the actuators' limit, or its rate
// beyond spacecraft.max_rate_deg_s (route_analysis.hpp, the check `simulate` makes). 000 eq 12's
// curvature limit is, in the seed's words, a rough estimate defining a class of routes that can
// certainly be imaged: exceeding it is a warning on the route, not a refusal.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/guidance/guidance_plan.hpp"
#include "core/mission/mission.hpp"
#include "core/simulation/route_simulation.hpp"
#include "core/util/progress.hpp"

namespace vizir {

struct PlanningOptions {
  GuidanceOptions guidance;  ///< its check_stretch is the actuators' check (set here)
  bool simulate = true;
  SimulationOptions simulation;
};

struct PlannedRoute {
  int route_index = 0;
  std::string name;
  bool requested = true;  ///< false: left out by guidance.only_route
  /// Why the route has no answer, in a user's words: "/routes/N ('name'): at t = ... s ...".
  std::string error;
  std::vector<std::string> warnings;  ///< "/routes/N ('name'): ..."
  /// Its stretches in plan->routes(): its legs, strips or looks and the slews between them.
  size_t first_stretch = 0, end_stretch = 0;
  /// The computed span; without an answer, the requested start and (a guess of) its end.
  double t0_s = 0.0, t1_s = 0.0;
  bool computed() const { return requested && error.empty(); }
};

struct MissionPlan {
  std::shared_ptr<const GuidancePlan> plan;  ///< null when no route has an answer
  std::vector<PlannedRoute> routes;          ///< one per route of the file, in the file's order
  /// One per stretch of plan->routes(), same order; empty when not simulated or on
  /// simulation_error.
  std::vector<RouteSimulation> simulation;
  std::string simulation_error;  ///< why the closed loop could not run (the mission as a whole)

  /// Every requested route without an answer (file order), then the simulation's error.
  std::vector<std::string> errors() const;
  std::vector<std::string> warnings() const;
  /// Index in plan->routes() of the stretch covering t (at a join, the one that starts), or -1.
  int stretchAt(double t_s) const;
};

/// Throws InputError for the mission as a whole (no route, a bad only_route, an orbit that cannot
/// be propagated) and Cancelled; a route or a simulation without an answer is recorded.
MissionPlan computeMissionPlan(const Mission& mission, const PlanningOptions& options = {},
                               const Progress& progress = {});

}  // namespace vizir
