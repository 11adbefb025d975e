// `vizir-cli represent`: every route's guidance (its stretches with route_index >= 0; slews are
// not represented) fitted by 7th-order MRP polynomials (core/guidance/mrp_fit.hpp) of the
// camera's inertial attitude Lambda = q_eci_from_cam, and the fit errors per route.
#pragma once

#include <string>
#include <vector>

#include "core/guidance/guidance_plan.hpp"
#include "core/guidance/mrp_fit.hpp"

namespace vizir {

struct RouteRepresentation {
  int route_index = 0;
  std::string name;
  std::vector<MrpInterval> intervals;  ///< of all the route's stretches, in time order
  double max_angle_error_rad = 0.0;
  double max_rate_error_rad_s = 0.0;
};

/// Program motion of one stretch: q_eci_from_cam, w_cam_eci, eps_cam_eci from its track.
InertialMotion inertialMotion(const GuidancePlan& plan, const RouteGuidance& stretch);

/// Errors are sampled every error_step_s.
std::vector<RouteRepresentation> representGuidance(const GuidancePlan& plan, double interval_s,
                                                   double error_step_s = 0.01);

/// fit.json (README): format, frame, interval, and per route the errors and the intervals'
/// coefficients.
std::string representationJson(const std::vector<RouteRepresentation>& routes, double interval_s);

}  // namespace vizir
