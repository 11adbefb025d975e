#include "core/guidance/stereo_pair.hpp"

#include <GeographicLib/Geodesic.hpp>
#include <cmath>
#include <sstream>

#include "core/earth/constants.hpp"
#include "core/guidance/area_strips.hpp"
#include "core/guidance/route_following_law.hpp"
#include "core/route/geodesic_route.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

Eigen::Vector3d targetEcef(const SegmentContext& ctx, const RouteSpec& spec) {
  return ctx.env.ellipsoid().toEcef_m(
      {spec.target_deg.lat_deg * kDegToRad, spec.target_deg.lon_deg * kDegToRad, spec.height_m});
}

double sightAngle(const GuidanceEnvironment& env, const Eigen::Vector3d& T, double t1, double t2) {
  const Eigen::Vector3d a = env.at(t1).ecef.r_m - T, b = env.at(t2).ecef.r_m - T;
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

StereoTimes planStereo(const SegmentContext& ctx, int k) {
  const RouteSpec& spec = ctx.mission.routes.at(k);
  const Eigen::Vector3d T = targetEcef(ctx, spec);
  const double window = spec.duration_s.value_or(kDefaultStereoWindow_s);
  StereoTimes st;
  st.closest_s = closestApproach_s(ctx.env, T, spec.start_s, spec.start_s + window);
  const double gamma = spec.convergence_deg * kDegToRad;
  double lo = 0.0, hi = 1.0;
  while (sightAngle(ctx.env, T, st.closest_s - hi, st.closest_s + hi) < gamma) {
    hi *= 2.0;
    if (hi > 2000.0) throw NoSolutionError("no pair of looks reaches this convergence angle");
  }
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (sightAngle(ctx.env, T, st.closest_s - mid, st.closest_s + mid) < gamma ? lo : hi) = mid;
  }
  st.first_s = st.closest_s - 0.5 * (lo + hi);
  st.second_s = st.closest_s + 0.5 * (lo + hi);
  return st;
}

std::vector<RouteGuidance> buildStereoPair(const SegmentContext& ctx, int k,
                                           std::vector<double>* look_times_s) {
  const RouteSpec& spec = ctx.mission.routes.at(k);
  const StereoTimes st = planStereo(ctx, k);
  const Ellipsoid& earth = ctx.env.ellipsoid();
  // Segment along the ground track azimuth at the target, centred on it.
  const SpacecraftSample sc = ctx.env.at(st.closest_s);
  const double lat = spec.target_deg.lat_deg * kDegToRad, lon = spec.target_deg.lon_deg * kDegToRad;
  const Eigen::Vector3d east(-std::sin(lon), std::cos(lon), 0.0);
  const Eigen::Vector3d north(-std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat));
  const double azi = std::atan2(sc.ecef.v_m_s.dot(east), sc.ecef.v_m_s.dot(north)) * kRadToDeg;
  const GeographicLib::Geodesic g(earth.a_m(), earth.f());
  double lat1 = 0, lon1 = 0, lat2 = 0, lon2 = 0;
  g.Direct(spec.target_deg.lat_deg, spec.target_deg.lon_deg, azi + 180.0, 0.5 * kStereoSegment_m, lat1, lon1);
  g.Direct(spec.target_deg.lat_deg, spec.target_deg.lon_deg, azi, 0.5 * kStereoSegment_m, lat2, lon2);
  auto curve = std::make_shared<GeodesicRoute>(earth, lat1 * kDegToRad, lon1 * kDegToRad,
                                               lat2 * kDegToRad, lon2 * kDegToRad, spec.height_m);
  // The segment that images its middle (the target) at t_look: shift its start until it does.
  auto look = [&](double t_look, double* t_target) {
    const double ground_speed = ctx.env.camera().image_speed_m_s *
                                (ctx.env.at(t_look).ecef.r_m - targetEcef(ctx, spec)).norm() /
                                ctx.env.camera().focal_length_m;
    double t0 = t_look - 0.5 * curve->length_m() / ground_speed;
    RouteGuidance seg;
    for (int it = 0; it < 6; ++it) {
      seg = buildPathSegment(ctx, k, curve, t0, 1e9);
      double a = seg.t0_s, b = seg.t1_s;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (a + b);
        (*seg.law->target(mid)->arc_length_m < 0.5 * curve->length_m() ? a : b) = mid;
      }
      *t_target = 0.5 * (a + b);
      if (std::abs(*t_target - t_look) < 1e-6) break;
      t0 += t_look - *t_target;
    }
    return seg;
  };
  double ta = 0, tb = 0;
  RouteGuidance first = look(st.first_s, &ta);
  RouteGuidance second = look(st.second_s, &tb);
  if (first.t0_s < spec.start_s) {
    std::ostringstream msg;
    msg << "the first look begins at t = " << first.t0_s << " s, before start_s = " << spec.start_s
        << " s (closest approach at " << st.closest_s << " s)";
    throw NoSolutionError(msg.str());
  }
  if (second.t0_s <= first.t1_s)
    throw NoSolutionError("the two looks overlap in time: the convergence angle is too small");
  if (look_times_s) *look_times_s = {ta, tb};
  RouteGuidance slew = buildSlew(ctx, first, second);
  return {first, slew, second};
}

}  // namespace vizir
