#include "core/opportunity/target_route.hpp"

#include <algorithm>
#include <cmath>

#include <GeographicLib/Geodesic.hpp>

#include "core/earth/constants.hpp"
#include "core/imaging/image_quality.hpp"
#include "core/planning/mission_plan.hpp"
#include "core/planning/route_start.hpp"

namespace vizir {
namespace {

/// A message of the one-route mission without its "/routes/0 ('name'): " (the route is ours).
std::string withoutRouteLabel(const std::string& m) {
  if (m.rfind("/routes/0", 0) != 0) return m;
  const size_t at = m.find(": ");
  return at == std::string::npos ? m : m.substr(at + 2);
}

}  // namespace

const char* toString(OpportunityVerdict v) {
  switch (v) {
    case OpportunityVerdict::Ok: return "ok";
    case OpportunityVerdict::SmearOver: return "smear over 0.5 px";
    case OpportunityVerdict::TooCurved: return "too curved";
    case OpportunityVerdict::NoAnswer: return "no answer";
  }
  return "no answer";
}

std::optional<RouteSpec> targetRoute(const Mission& mission, const GuidanceEnvironment& env,
                                     const TargetSpec& target, const ImagingWindow& window,
                                     std::string& why) {
  RouteSpec r;
  r.name = target.name;
  r.law = LawKind::RouteFollowing;
  if (target.kind == TargetKind::Area) {
    r.kind = RouteKind::Area;
    r.polygon_deg = target.polygon_deg;
    r.start_s = window.t0_s;
    return r;
  }
  r.kind = RouteKind::Orthodromic;
  const double t_mid = 0.5 * (window.t0_s + window.t1_s);
  const SpacecraftSample sc = env.at(t_mid);
  const LatLonDeg& p = target.point_deg;
  const double lat = p.lat_deg * kDegToRad, lon = p.lon_deg * kDegToRad;
  const Eigen::Vector3d east(-std::sin(lon), std::cos(lon), 0.0);
  const Eigen::Vector3d north(-std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat));
  const Eigen::Vector3d& v = sc.ecef.v_m_s;  // relative to the Earth
  const double azimuth_deg = std::atan2(v.dot(east), v.dot(north)) / kDegToRad;
  const double half_m = 0.5 * mission.imaging.value_or(ImagingSpec{}).strip_length_km * 1e3;
  const GeographicLib::Geodesic g(env.ellipsoid().a_m(), env.ellipsoid().f());
  LatLonDeg a, b;
  g.Direct(p.lat_deg, p.lon_deg, azimuth_deg + 180.0, half_m, a.lat_deg, a.lon_deg);
  g.Direct(p.lat_deg, p.lon_deg, azimuth_deg, half_m, b.lat_deg, b.lon_deg);
  if (a.lon_deg < -180.0) a.lon_deg += 360.0;
  if (b.lon_deg < -180.0) b.lon_deg += 360.0;
  r.points_deg = {a, b};
  const double duration = pathImagingTime_s(mission, env, r.points_deg, 0.0, t_mid);
  if (duration > window.t1_s - window.t0_s) {
    why = "the " + std::to_string(static_cast<int>(std::lround(2.0 * half_m / 1e3))) +
          " km route takes " + std::to_string(static_cast<int>(std::ceil(duration))) +
          " s, longer than the window";
    return std::nullopt;
  }
  r.start_s = std::clamp(t_mid - 0.5 * duration, window.t0_s, window.t1_s - duration);
  return r;
}

RouteQuality routeQuality(const Mission& mission, const RouteSpec& route) {
  Mission one = mission;
  one.routes = {route};
  PlanningOptions options;
  options.simulate = false;
  RouteQuality q;
  q.law = route.law;
  const MissionPlan computed = computeMissionPlan(one, options);
  const PlannedRoute& pr = computed.routes.at(0);
  if (!pr.computed()) {
    q.note = withoutRouteLabel(pr.error);
    return q;
  }
  q.t0_s = pr.t0_s;
  q.t1_s = pr.t1_s;
  double worst = 0.0;
  bool complete = true;
  for (size_t i = pr.first_stretch; i < pr.end_stretch; ++i) {
    const RouteGuidance& g = computed.plan->routes()[i];
    if (g.route_index < 0) continue;
    const double s = computed.plan->sample(g, 0.5 * (g.t0_s + g.t1_s)).smear_max_px;
    if (!std::isfinite(s)) complete = false;
    else worst = std::max(worst, s);
  }
  if (!complete) {
    q.note = "an array's sight misses the Earth at the route's middle";
    return q;
  }
  q.smear_px = worst;
  if (!pr.warnings.empty()) {
    q.verdict = OpportunityVerdict::TooCurved;
    q.note = withoutRouteLabel(pr.warnings.front());
  } else {
    q.verdict = worst > kSmearLimit_px ? OpportunityVerdict::SmearOver : OpportunityVerdict::Ok;
  }
  return q;
}

RouteQuality bestRouteQuality(const Mission& mission, RouteSpec& route) {
  route.law = LawKind::RouteFollowing;
  RouteQuality q = routeQuality(mission, route);
  if (q.verdict != OpportunityVerdict::SmearOver) return q;
  RouteSpec optimal = route;
  optimal.law = LawKind::Optimal;
  const RouteQuality o = routeQuality(mission, optimal);
  if (o.smear_px && *o.smear_px < *q.smear_px) {
    route = optimal;
    return o;
  }
  return q;
}

}  // namespace vizir
