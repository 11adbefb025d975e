#include "core/guidance/guidance_representation.hpp"

#include <nlohmann/json.hpp>

#include "core/earth/constants.hpp"
#include "core/guidance/slew.hpp"

namespace vizir {

InertialMotion inertialMotion(const GuidancePlan& plan, const RouteGuidance& stretch) {
  const GuidanceEnvironment* env = &plan.environment();
  const AttitudeTrack* track = &stretch.track;
  return [env, track](double t) {
    AttitudeSample a = camEciFromCamEcef(*env, t, track->at(t));
    a.q = a.q.conjugate();  // q_eci_from_cam: 001's Lambda
    return a;
  };
}

std::vector<RouteRepresentation> representGuidance(const GuidancePlan& plan, double interval_s,
                                                   double error_step_s) {
  std::vector<RouteRepresentation> out;
  for (const RouteGuidance& r : plan.routes()) {
    if (r.route_index < 0) continue;
    if (out.empty() || out.back().route_index != r.route_index) {
      out.emplace_back();
      out.back().route_index = r.route_index;
      out.back().name = r.name;
    }
    RouteRepresentation& rr = out.back();
    const InertialMotion motion = inertialMotion(plan, r);
    const MrpRepresentation rep(motion, r.t0_s, r.t1_s, interval_s);
    const MrpFitErrors e = rep.errors(motion, error_step_s);
    rr.max_angle_error_rad = std::max(rr.max_angle_error_rad, e.max_angle_rad);
    rr.max_rate_error_rad_s = std::max(rr.max_rate_error_rad_s, e.max_rate_rad_s);
    rr.intervals.insert(rr.intervals.end(), rep.intervals().begin(), rep.intervals().end());
  }
  return out;
}

std::string representationJson(const std::vector<RouteRepresentation>& routes, double interval_s) {
  nlohmann::json j;
  j["format"] = "vizir-fit/1";
  j["quaternion"] = "q_eci_from_cam";
  j["parameters"] = "modified Rodrigues sigma = e tan(theta/4), sigma(t) = sum a_s (t - t0_s)^s";
  j["interval_s"] = interval_s;
  j["routes"] = nlohmann::json::array();
  for (const RouteRepresentation& r : routes) {
    nlohmann::json jr;
    jr["route"] = r.route_index;
    jr["name"] = r.name;
    jr["max_angle_error_arcsec"] = r.max_angle_error_rad * kRadToDeg * 3600.0;
    jr["max_rate_error_deg_s"] = r.max_rate_error_rad_s * kRadToDeg;
    jr["intervals"] = nlohmann::json::array();
    for (const MrpInterval& iv : r.intervals) {
      nlohmann::json ji;
      ji["t0_s"] = iv.t0_s;
      ji["t1_s"] = iv.t1_s;
      ji["coefficients"] = nlohmann::json::array();
      for (const Eigen::Vector3d& a : iv.a) ji["coefficients"].push_back({a.x(), a.y(), a.z()});
      jr["intervals"].push_back(ji);
    }
    j["routes"].push_back(jr);
  }
  return j.dump(1) + "\n";
}

}  // namespace vizir
