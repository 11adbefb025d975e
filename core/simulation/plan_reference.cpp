#include "core/simulation/plan_reference.hpp"

#include <algorithm>

#include "core/guidance/inertial_attitude.hpp"

namespace vizir {

Eigen::Quaterniond cameraFromBody(const CameraSpec& camera) {
  const auto& m = camera.mount_quat_cam_from_body;
  return Eigen::Quaterniond(m[0], m[1], m[2], m[3]).normalized();
}

ReferenceAttitude routeReferenceAt(const GuidancePlan& plan, const RouteGuidance& route,
                                   const Eigen::Quaterniond& q_cam_from_body, double t_s) {
  const double t = std::clamp(t_s, route.t0_s, route.t1_s);
  const GuidanceEnvironment& env = plan.environment();
  const InertialAttitude cam =
      inertialAttitude(route.track.at(t), env.earthRotation().R_ecef_from_eci(t));
  const Eigen::Quaterniond q_body_from_cam = q_cam_from_body.conjugate();
  const Eigen::Matrix3d R_body_from_cam = q_body_from_cam.toRotationMatrix();
  ReferenceAttitude ref;
  ref.q_body_from_eci = (q_body_from_cam * cam.q_cam_from_eci).normalized();
  ref.w_body_eci_rad_s = R_body_from_cam * cam.w_cam_eci_rad_s;
  ref.eps_body_eci_rad_s2 = R_body_from_cam * cam.eps_cam_eci_rad_s2;
  return ref;
}

ReferenceAttitudeFn routeReference(const GuidancePlan& plan, const RouteGuidance& route,
                                   const Eigen::Quaterniond& q_cam_from_body) {
  return [&plan, &route, q_cam_from_body](double t_s) {
    return routeReferenceAt(plan, route, q_cam_from_body, t_s);
  };
}

size_t stretchIndexAt(const std::vector<const RouteGuidance*>& stretches, double t_s) {
  const auto after = std::upper_bound(stretches.begin(), stretches.end(), t_s,
                                      [](double t, const RouteGuidance* r) { return t < r->t0_s; });
  return after == stretches.begin() ? 0 : static_cast<size_t>(after - stretches.begin()) - 1;
}

ReferenceAttitudeFn planReference(const GuidancePlan& plan, std::vector<const RouteGuidance*> stretches,
                                  const Eigen::Quaterniond& q_cam_from_body) {
  return [&plan, stretches = std::move(stretches), q_cam_from_body](double t_s) {
    return routeReferenceAt(plan, *stretches[stretchIndexAt(stretches, t_s)], q_cam_from_body, t_s);
  };
}

OrbitEnvironmentFn planEnvironment(const GuidancePlan& plan) {
  const GuidanceEnvironment& env = plan.environment();
  return [&env](double t_s) {
    const StateEci s = env.ephemeris().stateAt(t_s);
    OrbitEnvironment o;
    o.r_eci_m = s.r_m;
    o.v_eci_m_s = s.v_m_s;
    o.R_ecef_from_eci = env.earthRotation().R_ecef_from_eci(t_s);
    return o;
  };
}

}  // namespace vizir
