// The closed-loop simulation of one route along its guidance (issue 5): ClosedLoop
// (core/control/closed_loop.hpp) with the reference and environment of the plan
// (plan_reference.hpp), started at the route's start from the scenario's initial errors
// (simulation.initial_attitude_error_deg / initial_rate_error_deg_s), then every output row
// turned into what the camera sees:
//   - the actual attitude, rate and acceleration in camera axes (through the mount), relative to
//     ECI and ECEF, in a GuidanceSample so that sim.csv has guidance.csv's columns;
//   - the actual boresight's ground point: the ray from the spacecraft along camera +Z
//     intersected with the ellipsoid raised by the route height (core/earth/ray_ellipsoid.hpp);
//     pointing_error_m is its distance (straight line, ECEF) from the guidance target;
//   - the actual residual IMV at the reference array's centre and edges (exact IMV of the actual
//     attitude and rate, core/imaging/sight.hpp) and the IMV error = actual - guidance there.
// A boresight that misses the Earth gives no ground point: those fields are NaN (empty in CSV).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/control/closed_loop.hpp"
#include "core/guidance/guidance_plan.hpp"
#include "core/simulation/route_analysis.hpp"
#include "core/util/progress.hpp"

namespace vizir {

struct SimulationOptions {
  std::optional<double> output_step_s;  ///< a multiple of controller.period_s; unset: the period
  bool check_actuators = true;          ///< checkActuatorsCanFollow() before running
  bool keep_rows = true;                ///< false: figures only (Monte Carlo)
  std::optional<Eigen::Vector3d> initial_attitude_error_deg;  ///< unset: the scenario's
  std::optional<Eigen::Vector3d> initial_rate_error_deg_s;
  double atmosphere_density_scale = 1.0;
};

struct SimRow {
  GuidanceSample actual;  ///< attitude columns: the simulated attitude; target: actual boresight
  ClosedLoopSample loop;
  double pointing_error_m = 0.0;
  ImageVelocity imv_error_centre, imv_error_left, imv_error_right;  ///< actual - guidance, m/s
  double smear_px = 0.0;  ///< of the largest actual residual IMV at the array's centre and edges
};

/// Simulated maxima of one route (over its rows; attitude/rate over every control instant).
struct SimFigures {
  double max_pointing_error_m = 0.0;
  double max_imv_long_error_m_s = 0.0;   ///< |dVx| at the centre and both edges
  double max_imv_trans_error_m_s = 0.0;  ///< |dVz|
  double max_smear_px = 0.0;
  double max_attitude_error_rad = 0.0;
  double max_rate_error_rad_s = 0.0;
  double saturated_fraction = 0.0;
  double boresight_missed_fraction = 0.0;
  double max_wheel_momentum_N_m_s = 0.0;
};

struct RouteSimulation {
  int route_index = 0;
  std::string name;
  double t0_s = 0.0, t1_s = 0.0;
  RouteAnalysis analysis;
  SimFigures figures;
  std::vector<SimRow> rows;
};

/// Throws InputError (bad gains, step, inertia), NoSolutionError (actuators cannot follow),
/// Cancelled (progress.cancel set).
RouteSimulation simulateRoute(const Mission& mission, const GuidancePlan& plan, const RouteGuidance& route,
                              const SimulationOptions& options = {}, const Progress& progress = {});

}  // namespace vizir
