// What can be said about a route's closed loop before simulating it (seed 000 §3.3-3.5):
//
// - M_max per body axis, the torque the loop cannot cancel, swept along the reference at every
//   control period: the disturbances the controller does not model (aerodynamic, magnetic, and
//   the gravity gradient minus the controller's estimate made with its own inertia), the inertia
//   error of 000 §3.2, M_in = -(dJ eps_ref + w_ref x dJ w_ref) with dJ = inertia_error, the dead
//   band (a commanded torque below min_torque is not produced: up to min_torque per wheel, times
//   the wheel axes' components), and the zero-order hold of the feed-forward torque over one
//   control period (|dM_req/dt| T). Then the §3.3 bounds for the case (all three damping cases,
//   core/control/error_bounds.hpp) with the per-axis diagonal of the true inertia.
// - §3.4 estimates: pointing rho_max |alpha|_bound, IMV from the bounds, the largest reference rate
//   and V*.
// - §3.5: w_max = sqrt(M0 / max|J_ii - J_jj|) and the curvature limit of eq 12 at the largest
//   range; the route's ground curvature: the geodesic curvature of the guidance's ground trace
//   (the target points every second), by the turning of consecutive chords projected on the
//   local tangent plane, per unit length.
// - The torque the guidance needs if tracked exactly, M_req = J_c eps_ref + w_ref x J_c w_ref
//   (000 eq 7 with zero errors and no disturbance; J_c the controller's inertia), against what
//   the actuators can give: per axis for the ideal torquer, per wheel (minimum-norm split) for
//   wheels. peak_torque_ratio > 1 means the actuators can never follow the route.
#pragma once

#include <array>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "core/control/controller_gains.hpp"
#include "core/control/error_bounds.hpp"
#include "core/guidance/guidance_plan.hpp"
#include "core/mission/mission.hpp"

namespace vizir {

struct RouteAnalysis {
  ControllerGains gains;
  Eigen::Vector3d max_unmodelled_torque_N_m = Eigen::Vector3d::Zero();  ///< M_max per body axis
  ErrorBounds bounds;
  double max_reference_rate_rad_s = 0.0;  ///< |w_cam_eci| of the guidance
  double max_reference_rate_t_s = 0.0;    ///< where it is reached
  double max_range_m = 0.0;
  double pointing_error_estimate_m = 0.0;
  ImvErrorEstimate imv_error_estimate;
  double max_rate_estimate_rad_s = 0.0;  ///< 000 §3.5 w_max
  double curvature_limit_1_m = 0.0;      ///< 000 eq 12
  double max_curvature_1_m = 0.0;        ///< of the guidance's ground trace
  double peak_torque_ratio = 0.0;        ///< max over the route of required / available
  double peak_torque_t_s = 0.0;
  double peak_required_torque_N_m = 0.0;  ///< the axis (or wheel) torque at that time
  double torque_limit_N_m = 0.0;          ///< per axis (torquer) or per wheel
};

/// Sweeps the route every controller.period_s (InputError on bad gains or inertia).
RouteAnalysis analyseRoute(const Mission& mission, const GuidancePlan& plan, const RouteGuidance& route);

/// What the actuators cannot do along the route, in a user's words with the time: the torque
/// (peak_torque_ratio > 1) or, when the spacecraft has max_rate_deg_s, the reference rate beyond
/// it. Empty when they can follow it.
std::string actuatorShortfall(const RouteAnalysis& analysis, std::optional<double> max_rate_deg_s);

/// Throws NoSolutionError naming the route (/routes/N) with actuatorShortfall() when not empty.
void checkActuatorsCanFollow(const RouteAnalysis& analysis, const RouteGuidance& route,
                             std::optional<double> max_rate_deg_s = std::nullopt);

}  // namespace vizir
