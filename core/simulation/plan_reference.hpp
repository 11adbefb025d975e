// The closed loop's two callbacks (core/control/closed_loop.hpp) built from a guidance plan.
//
// Reference: the route's guidance track (camera axes relative to ECEF) turned inertial
// (core/guidance/inertial_attitude.hpp) and then into body axes by the camera mount
// q_cam_from_body (constant, so rates and accelerations rotate the same way):
//   q_body_from_eci = q_cam_from_body^-1 (x) q_cam_from_eci,
//   w_body_eci = R_body_from_cam w_cam_eci,   eps_body_eci = R_body_from_cam eps_cam_eci.
// For now a reference exists only on a route's span (slews between routes are being written on
// another branch): simulateRoute() runs each route separately from the scenario's initial errors.
// Once slews exist, a plan-wide ReferenceAttitudeFn (routes and slews joined by time) drops in
// here beside routeReference() with the same signature, and one ClosedLoop::run covers the plan.
//
// Environment: the plan's ephemeris (r, v in ECI) and Earth rotation (R_ecef_from_eci), nothing
// else: the disturbance code only needs these.
#pragma once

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

/// Orbit environment from the plan's ephemeris and Earth rotation.
OrbitEnvironmentFn planEnvironment(const GuidancePlan& plan);

}  // namespace vizir
