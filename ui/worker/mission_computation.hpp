// One computation of a mission for the views: the guidance of every route (each on its own, so
// one route out of reach does not hide the others), then the closed-loop simulation of each
// route along its guidance (core/simulation/route_simulation.hpp, as `vizir-cli simulate`), the
// per-route errors, and the spacecraft's environment over the mission span for the ground track. Immutable once built; shared between
// the worker thread that builds it and the views that read it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/guidance/guidance_environment.hpp"
#include "core/guidance/guidance_plan.hpp"
#include "core/mission/mission.hpp"
#include "core/simulation/route_simulation.hpp"
#include "core/util/progress.hpp"
#include "ui/worker/ground_geometry.hpp"

namespace vizir::ui {

/// Output step of the simulation for the views (rounded to a multiple of controller.period_s).
constexpr double kSimOutputStep_s = 0.5;

struct RouteOutcome {
  std::shared_ptr<const GuidancePlan> plan;  ///< null when the route has no guidance
  const RouteGuidance* guidance = nullptr;   ///< inside plan
  std::string error;                         ///< InputError/NoSolutionError text, names the route
  std::shared_ptr<const RouteSimulation> simulation;  ///< null without guidance or on sim_error
  std::string sim_error;  ///< why the closed loop could not be simulated (names the route)
  double t0_s = 0.0, t1_s = 0.0;             ///< computed span, or the requested one on error
  RouteGround ground;                        ///< empty without guidance
};

struct ComputeResult {
  Mission mission;                  ///< the snapshot that was computed
  std::vector<std::string> errors;  ///< validation messages, then route and simulation errors
  std::vector<RouteOutcome> routes; ///< one per mission route (empty when the mission is invalid)
  std::shared_ptr<const GuidanceEnvironment> environment;  ///< null when the orbit is invalid
  double span_t0_s = 0.0, span_t1_s = 0.0;                 ///< what environment covers
  std::vector<GeoTimePoint> ground_track;                  ///< sub-satellite points
  /// The whole mission's plan (as `vizir-cli guidance`), for its slews between routes; null
  /// when a route failed or the slews could not be planned (then in `errors`).
  std::shared_ptr<const GuidancePlan> full_plan;

  /// The route whose span contains t (the first one), or -1.
  int routeAt(double t_s) const;
};

/// Computes everything for `mission` (a copy is kept in the result). Throws Cancelled when
/// progress's flag is set; any other problem is recorded in the result, never thrown.
std::shared_ptr<const ComputeResult> computeMission(const Mission& mission,
                                                    const Progress& progress = {});

}  // namespace vizir::ui
