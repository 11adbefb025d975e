// The closed-loop simulation along the guidance (doc/models.md §7): ClosedLoop
// (core/control/closed_loop.hpp) with the reference and environment of the plan
// (plan_reference.hpp). simulatePlan() runs ONE loop from the first stretch's start to the last
// one's end, through the slews between routes (the reference follows the stretch covering t),
// with the scenario's initial errors (simulation.initial_attitude_error_deg /
// initial_rate_error_deg_s) applied once at the start: a route after a slew starts from the
// errors the loop carried through the slew. Every output row is then turned into what the camera
// sees, on the stretch covering its time:
//   - the actual attitude, rate and acceleration in camera axes (through the mount), relative to
//     ECI and ECEF, in a GuidanceSample so that sim.csv has guidance.csv's columns (route -1 on
//     slews);
//   - the actual boresight's ground point: the ray from the spacecraft along camera +Z
//     intersected with the ellipsoid raised by the route height (core/earth/ray_ellipsoid.hpp);
//     pointing_error_m is the geodesic distance on the ellipsoid (GeographicLib Geodesic
//     Inverse) between its geodetic foot point and the guidance target's;
//   - the actual residual IMV at the reference array's centre and edges (exact IMV of the actual
//     attitude and rate, core/imaging/sight.hpp) and the IMV error = actual - guidance there;
//   - the camera's line rates as the guidance commands them (line_rate_hz, guidance.csv's at the
//     same time) and the smear of the actual image motion against them, over every array and
//     zone (smear_max_px; core/imaging/image_quality.hpp, the guidance's own definition).
// A boresight (actual, or on a slew the guidance's) that misses the Earth gives no ground point:
// those fields are NaN (empty in CSV). Figures are kept per stretch; mission_figures.hpp combines
// them. The route analysis (000 §3.3-3.5) and the actuator check are made for imaging stretches
// only: slews are planned within the torque limit (core/guidance/slew.hpp).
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
};

/// One closed-loop sample on `route` as a row: the actual camera state in guidance.csv's terms,
/// the smear of the actual image motion at the guidance's line rates (actual.smear_max_px).
SimRow simulatedRow(const GuidancePlan& plan, const RouteGuidance& route,
                    const Eigen::Quaterniond& q_cam_from_body, const ClosedLoopSample& sample);

/// Simulated maxima of one stretch (over its rows; attitude/rate over every control instant).
struct SimFigures {
  double max_pointing_error_m = 0.0;
  double max_imv_long_error_m_s = 0.0;   ///< |dVx| at the centre and both edges
  double max_imv_trans_error_m_s = 0.0;  ///< |dVz|
  double max_smear_px = 0.0;  ///< of actual.smear_max_px
  double max_attitude_error_rad = 0.0;
  double max_rate_error_rad_s = 0.0;
  double saturated_fraction = 0.0;  ///< share of the duration with saturated control periods
  double boresight_missed_fraction = 0.0;
  double max_wheel_momentum_N_m_s = 0.0;
};

struct RouteSimulation {
  int route_index = 0;  ///< -1: a slew
  bool slew() const { return route_index < 0; }
  std::string name;
  double t0_s = 0.0, t1_s = 0.0;
  RouteAnalysis analysis;
  SimFigures figures;
  std::vector<SimRow> rows;
};

/// One loop over `stretches` (time order, non-empty, consecutive ones joined), one
/// RouteSimulation per stretch. Throws InputError (bad gains, step, inertia), NoSolutionError
/// (actuators cannot follow an imaging stretch), Cancelled (progress.cancel set).
std::vector<RouteSimulation> simulateStretches(const Mission& mission, const GuidancePlan& plan,
                                               const std::vector<const RouteGuidance*>& stretches,
                                               const SimulationOptions& options = {}, const Progress& progress = {});

/// simulateStretches over every stretch of the plan (routes and slews).
std::vector<RouteSimulation> simulatePlan(const Mission& mission, const GuidancePlan& plan,
                                          const SimulationOptions& options = {}, const Progress& progress = {});

/// One stretch alone, from the initial errors at its start.
RouteSimulation simulateRoute(const Mission& mission, const GuidancePlan& plan, const RouteGuidance& route,
                              const SimulationOptions& options = {}, const Progress& progress = {});

}  // namespace vizir
