#include "core/planning/route_visibility.hpp"

#include <algorithm>
#include <cmath>

#include "core/earth/ellipsoid_normal.hpp"
#include "core/imaging/visibility_rule.hpp"
#include "core/math/angles.hpp"

namespace vizir {
namespace {

constexpr double kEdgeTolerance_s = 0.05;

}  // namespace

PointLook lookAt(const SpacecraftSample& sc, const Ellipsoid& earth, const LatLonDeg& p, double height_m) {
  const Eigen::Vector3d target = earth.toEcef_m({p.lat_deg * kDegToRad, p.lon_deg * kDegToRad, height_m});
  const Eigen::Vector3d& r = sc.ecef.r_m;
  const Eigen::Vector3d sight = (target - r).normalized();
  const double lat = p.lat_deg * kDegToRad, lon = p.lon_deg * kDegToRad;
  PointLook look;
  look.above_horizon = sightEntersSurface(sight, ellipsoidNormalEcef(lat, lon));
  look.off_nadir_deg = offNadirAngle_rad(sight, r) / kDegToRad;
  return look;
}

bool routeSeenAt(const GuidanceEnvironment& env, const std::vector<LatLonDeg>& points, double height_m,
                 double max_off_nadir_deg, double t_s) {
  if (points.empty()) return false;
  const SpacecraftSample sc = env.at(t_s);
  for (const LatLonDeg& p : points) {
    const PointLook l = lookAt(sc, env.ellipsoid(), p, height_m);
    if (!l.above_horizon || l.off_nadir_deg > max_off_nadir_deg) return false;
  }
  return true;
}

std::vector<TimeWindow> visibilityWindows(const GuidanceEnvironment& env, const std::vector<LatLonDeg>& points,
                                          double height_m, double max_off_nadir_deg, double t0_s, double t1_s,
                                          double step_s) {
  std::vector<TimeWindow> out;
  if (points.empty() || !(t1_s > t0_s) || !(step_s > 0.0)) return out;
  auto seen = [&](double t) { return routeSeenAt(env, points, height_m, max_off_nadir_deg, t); };
  // The change between a (state sa) and b, to kEdgeTolerance_s.
  auto edge = [&](double a, double b, bool sa) {
    while (b - a > kEdgeTolerance_s) {
      const double m = 0.5 * (a + b);
      (seen(m) == sa ? a : b) = m;
    }
    return sa ? a : b;  // the last seen instant (a falling edge) or the first (a rising one)
  };
  const int n = std::max(1, static_cast<int>(std::ceil((t1_s - t0_s) / step_s)));
  double prev_t = t0_s;
  bool prev = seen(t0_s);
  double open = t0_s;
  for (int i = 1; i <= n; ++i) {
    const double t = std::min(t1_s, t0_s + i * step_s);
    const bool now = seen(t);
    if (now && !prev) open = edge(prev_t, t, false);
    if (!now && prev) out.push_back({open, edge(prev_t, t, true)});
    prev = now;
    prev_t = t;
  }
  if (prev) out.push_back({open, t1_s});
  return out;
}

std::optional<double> snapIntoWindows(const std::vector<TimeWindow>& windows, double t_s) {
  std::optional<double> best;
  double bestGap = 1e300;
  for (const TimeWindow& w : windows) {
    const double snapped = std::clamp(t_s, w.t0_s, w.t1_s);
    const double gap = std::abs(snapped - t_s);
    if (gap < bestGap) {
      bestGap = gap;
      best = snapped;
    }
  }
  return best;
}

double minOffNadirDeg(const GuidanceEnvironment& env, const LatLonDeg& p, double height_m, double t0_s,
                      double t1_s, double step_s) {
  double best = 180.0;
  const int n = std::max(1, static_cast<int>(std::ceil((t1_s - t0_s) / step_s)));
  for (int i = 0; i <= n; ++i) {
    const double t = std::min(t1_s, t0_s + i * step_s);
    const PointLook l = lookAt(env.at(t), env.ellipsoid(), p, height_m);
    if (l.above_horizon) best = std::min(best, l.off_nadir_deg);
  }
  return best;
}

}  // namespace vizir
