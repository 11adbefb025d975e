#include "core/planning/route_start.hpp"

#include <algorithm>
#include <cmath>

#include <GeographicLib/Geodesic.hpp>

#include "core/earth/constants.hpp"
#include "core/math/minimize_1d.hpp"

namespace vizir {
namespace {

constexpr double kWindowStep_s = 10.0;

// Worst off-nadir angle of the points at t (deg); 180 when one is below its horizon.
double worstOffNadirDeg(const GuidanceEnvironment& env, const std::vector<LatLonDeg>& points,
                        double height_m, double t_s) {
  const SpacecraftSample sc = env.at(t_s);
  double worst = 0.0;
  for (const LatLonDeg& p : points) {
    const PointLook l = lookAt(sc, env.ellipsoid(), p, height_m);
    worst = std::max(worst, l.above_horizon ? l.off_nadir_deg : 180.0);
  }
  return worst;
}

double pathLength_m(const Ellipsoid& earth, const std::vector<LatLonDeg>& points) {
  const GeographicLib::Geodesic g(earth.a_m(), earth.f());
  double length = 0.0;
  for (size_t i = 1; i < points.size(); ++i) {
    double s12 = 0.0;
    g.Inverse(points[i - 1].lat_deg, points[i - 1].lon_deg, points[i].lat_deg, points[i].lon_deg, s12);
    length += s12;
  }
  return length;
}

}  // namespace

double pathImagingTime_s(const Mission& mission, const GuidanceEnvironment& env,
                         const std::vector<LatLonDeg>& points, double height_m, double t_s) {
  const SpacecraftSample sc = env.at(t_s);
  const LatLonDeg& p = points[points.size() / 2];
  const Eigen::Vector3d target =
      env.ellipsoid().toEcef_m({p.lat_deg * kDegToRad, p.lon_deg * kDegToRad, height_m});
  const double range_m = (target - sc.ecef.r_m).norm();
  const double ground_speed_m_s =
      mission.camera.image_speed_mm_s * 1e-3 * range_m / mission.camera.focal_length_m;
  return pathLength_m(env.ellipsoid(), points) / ground_speed_m_s;
}

std::optional<RouteStart> bestRouteStart(const Mission& mission, const RouteSpec& spec,
                                         const std::vector<LatLonDeg>& points,
                                         const GuidanceEnvironment& env, double t0_s, double t1_s) {
  if (points.empty() || !(t1_s > t0_s)) return std::nullopt;
  const double limit = mission.spacecraft.max_off_nadir_deg;
  const std::vector<TimeWindow> windows =
      visibilityWindows(env, points, spec.height_m, limit, t0_s, t1_s, kWindowStep_s);
  std::optional<RouteStart> best;
  double best_worst = 1e300;
  for (const TimeWindow& w : windows) {
    // The best-seen instant of this pass (the worst off-nadir is unimodal over one pass).
    auto f = [&](double t) { return worstOffNadirDeg(env, points, spec.height_m, t); };
    const Minimum1d m = brentMinimize(f, w.t0_s, w.t1_s, 0.05);
    double duration = 0.0;
    switch (spec.kind) {
      case RouteKind::Track: duration = spec.duration_s.value_or(kDefaultTrackDuration_s); break;
      case RouteKind::Orthodromic:
      case RouteKind::Curve: {
        duration = pathImagingTime_s(mission, env, points, spec.height_m, m.x);
        if (spec.duration_s) duration = std::min(duration, *spec.duration_s);
        break;
      }
      default: duration = 0.0; break;
    }
    if (w.t1_s - w.t0_s < duration) continue;  // the whole route does not fit in this pass
    RouteStart s;
    s.t_best_s = m.x;
    s.duration_s = duration;
    s.window = w;
    s.start_s = spec.kind == RouteKind::Area || spec.kind == RouteKind::Stereo
                    ? w.t0_s
                    : std::clamp(m.x - 0.5 * duration, w.t0_s, w.t1_s - duration);
    // The pass nearest to where the route was drawn: the one seeing it most nearly from above.
    if (m.f < best_worst) {
      best_worst = m.f;
      best = s;
    }
  }
  return best;
}

}  // namespace vizir
