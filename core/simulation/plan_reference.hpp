// The closed loop's two callbacks (core/control/closed_loop.hpp) built from a guidance plan.
//
// Reference: the route's guidance track (camera axes relative to ECEF) turned inertial
// (core/guidance/inertial_attitude.hpp) and then into body axes by the camera mount
// q_cam_from_body (constant, so rates and accelerations rotate the same way):
//   q_body_from_eci = q_cam_from_body^-1 (x) q_cam_from_eci,
//   w_body_eci = R_body_from_cam w_cam_eci,   eps_body_eci = R_body_from_cam eps_cam_eci.
// Over several stretches (routes and the slews joining them, GuidancePlan::routes() in time
// order), planReference() follows the stretch covering t: at a join, shared by the stretch that
// ends and the one that starts, the one that starts (the slews match attitude, rate and
// acceleration there, core/guidance/slew.hpp, so the choice does not change the reference).
//
// Environment: the plan's ephemeris (r, v in ECI) and Earth rotation (R_ecef_from_eci), nothing
// else: the disturbance code only needs these.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "core/control/reference_attitude.hpp"
#include "core/disturbance/orbit_environment.hpp"
#include "core/guidance/guidance_plan.hpp"

namespace vizir {

/// The mount of the scenario (camera.mount_quat_cam_from_body, w x y z), normalised.
Eigen::Quaterniond cameraFromBody(const CameraSpec& camera);

/// Reference on [route.t0_s, route.t1_s] (clamped outside). `plan` must outlive the function.
ReferenceAttitudeFn routeReference(const GuidancePlan& plan, const RouteGuidance& route,
                                   const Eigen::Quaterniond& q_cam_from_body);

/// Reference at one time (what routeReference's function returns).
ReferenceAttitude routeReferenceAt(const GuidancePlan& plan, const RouteGuidance& route,
                                   const Eigen::Quaterniond& q_cam_from_body, double t_s);

/// Index into `stretches` (time order, non-empty) of the one covering t: the last whose t0_s <= t
/// (the first before the start, the last after the end).
size_t stretchIndexAt(const std::vector<const RouteGuidance*>& stretches, double t_s);

/// Reference over the stretches' whole span; `plan` and the stretches must outlive the function.
ReferenceAttitudeFn planReference(const GuidancePlan& plan, std::vector<const RouteGuidance*> stretches,
                                  const Eigen::Quaterniond& q_cam_from_body);

/// Orbit environment from the plan's ephemeris and Earth rotation.
OrbitEnvironmentFn planEnvironment(const GuidancePlan& plan);

}  // namespace vizir
