// The window's view of one computation of a mission: core/planning/mission_plan.hpp's
// computeMissionPlan (what `vizir-cli guidance` and `simulate` run: the plan once, the closed loop
// once through it), indexed for the views by route of the file and by stretch, with the ground
// geometry the map draws (core/planning/ground_geometry.hpp). Each route stands alone: a route
// that is invalid (its own fields: validation messages under /routes/N) or has no answer carries
// its message; the others are computed. Immutable once built; shared between the worker thread
// that builds it and the views that read it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/guidance/guidance_environment.hpp"
#include "core/guidance/guidance_plan.hpp"
#include "core/mission/mission.hpp"
#include "core/planning/ground_geometry.hpp"
#include "core/planning/mission_plan.hpp"
#include "core/simulation/route_simulation.hpp"
#include "core/util/progress.hpp"

namespace vizir::ui {

/// Output step of the simulation for the views (rounded to a multiple of controller.period_s):
/// `vizir --export` writes sim.csv at it, as `vizir-cli simulate --step` with the rounded value.
constexpr double kSimOutputStep_s = 0.5;

/// One stretch of a route (a leg, strip, look, or a slew between them) and its closed loop.
struct StretchOutcome {
  const RouteGuidance* guidance = nullptr;            ///< in the plan
  std::shared_ptr<const RouteSimulation> simulation;  ///< null when not simulated
};

struct RouteOutcome {
  std::shared_ptr<const GuidancePlan> plan;  ///< the mission's one plan; null without an answer
  const RouteGuidance* guidance = nullptr;   ///< its first stretch, inside plan
  std::vector<StretchOutcome> stretches;     ///< all its stretches in time order
  std::string error;                         ///< why it has no answer (names /routes/N)
  std::vector<std::string> warnings;         ///< e.g. 000 eq 12 exceeded (names /routes/N)
  /// The closed loop over the route's whole span (its stretches' rows in order); null without.
  std::shared_ptr<const RouteSimulation> simulation;
  std::string sim_error;                     ///< why the closed loop could not run
  double t0_s = 0.0, t1_s = 0.0;             ///< computed span, or the requested one on error
  std::vector<RouteGround> ground;           ///< one per imaging stretch; empty without guidance

  /// The stretch covering t (the nearest one outside the span); null without guidance.
  const StretchOutcome* stretchAt(double t_s) const;
  /// The guidance at t on the stretch covering it (plan and guidance set).
  GuidanceSample sampleAt(double t_s) const;
};

struct ComputeResult {
  Mission mission;                  ///< the snapshot that was computed
  std::vector<std::string> errors;  ///< validation messages, then route and simulation errors
  std::vector<std::string> warnings;
  std::vector<RouteOutcome> routes; ///< one per mission route (the file's order)
  /// The core's computation (what `--export` writes); null when the mission as a whole is invalid.
  std::shared_ptr<const MissionPlan> computation;
  std::shared_ptr<const GuidanceEnvironment> environment;  ///< null when the orbit is invalid
  double span_t0_s = 0.0, span_t1_s = 0.0;                 ///< what environment covers
  std::vector<GeoTimePoint> ground_track;                  ///< sub-satellite points
  /// The whole mission's plan (computation->plan): routes and the slews between them.
  std::shared_ptr<const GuidancePlan> full_plan;

  /// The route whose span contains t (the first one), or -1.
  int routeAt(double t_s) const;
};

/// Computes everything for `mission` (a copy is kept in the result). Throws Cancelled when
/// progress's flag is set; any other problem is recorded in the result, never thrown.
std::shared_ptr<const ComputeResult> computeMission(const Mission& mission,
                                                    const Progress& progress = {});

/// The options of the window's computation (what `vizir-cli simulate` runs with --step equal to
/// the rounded kSimOutputStep_s).
PlanningOptions windowPlanningOptions(const Mission& mission);

}  // namespace vizir::ui
