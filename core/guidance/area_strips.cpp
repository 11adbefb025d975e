#include "core/guidance/area_strips.hpp"

#include <GeographicLib/AzimuthalEquidistant.hpp>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "core/earth/constants.hpp"
#include "core/mission/mission_limits.hpp"
#include "core/route/geodesic_route.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

using Pt = Eigen::Vector2d;  // (along, across) in the strip frame, metres

// Sutherland-Hodgman clip of a polygon to the half-plane sign * (across - c) <= 0.
std::vector<Pt> clip(const std::vector<Pt>& poly, double c, double sign) {
  std::vector<Pt> out;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Pt& a = poly[i];
    const Pt& b = poly[(i + 1) % poly.size()];
    const double da = sign * (a.y() - c), db = sign * (b.y() - c);
    if (da <= 0) out.push_back(a);
    if ((da < 0 && db > 0) || (da > 0 && db < 0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

}  // namespace

double closestApproach_s(const GuidanceEnvironment& env, const Eigen::Vector3d& p, double t0,
                         double t1) {
  auto d = [&](double t) { return (env.at(t).ecef.r_m - p).norm(); };
  double best = t0, best_d = d(t0);
  for (double t = t0; t <= t1; t += 5.0)
    if (const double dt = d(t); dt < best_d) best_d = dt, best = t;
  double a = std::max(t0, best - 5.0), b = std::min(t1, best + 5.0);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int i = 0; i < 60; ++i) {
    const double x1 = b - g * (b - a), x2 = a + g * (b - a);
    (d(x1) < d(x2) ? b : a) = d(x1) < d(x2) ? x2 : x1;
  }
  return 0.5 * (a + b);
}

std::vector<StripPlan> planStrips(const SegmentContext& ctx, int k, double* t_closest_s) {
  const RouteSpec& spec = ctx.mission.routes.at(k);
  const Ellipsoid& earth = ctx.env.ellipsoid();
  // Centroid of the vertices (longitudes unwrapped about the first).
  double lat0 = 0.0, lon0 = 0.0;
  const double lon_ref = spec.polygon_deg.front().lon_deg;
  for (const LatLonDeg& p : spec.polygon_deg) {
    lat0 += p.lat_deg;
    lon0 += lon_ref + std::remainder(p.lon_deg - lon_ref, 360.0);
  }
  lat0 /= spec.polygon_deg.size();
  lon0 /= spec.polygon_deg.size();
  const Eigen::Vector3d centre = earth.toEcef_m({lat0 * kDegToRad, lon0 * kDegToRad, 0.0});
  const double window = spec.duration_s.value_or(kDefaultAreaWindow_s);
  const double tc = closestApproach_s(ctx.env, centre, spec.start_s, spec.start_s + window);
  if (t_closest_s) *t_closest_s = tc;
  const SpacecraftSample sc = ctx.env.at(tc);
  // Ground track direction at the centroid: the spacecraft's ECEF velocity in the local plane.
  const double sl = std::sin(lat0 * kDegToRad), cl = std::cos(lat0 * kDegToRad);
  const double so = std::sin(lon0 * kDegToRad), co = std::cos(lon0 * kDegToRad);
  const Eigen::Vector3d east(-so, co, 0.0), north(-sl * co, -sl * so, cl);
  const Eigen::Vector2d along = Eigen::Vector2d(sc.ecef.v_m_s.dot(east), sc.ecef.v_m_s.dot(north)).normalized();
  const Eigen::Vector2d right(along.y(), -along.x());
  const DetectorArray& arr = ctx.env.camera().arrays.at(spec.reference_array);
  const double range = (sc.ecef.r_m - centre).norm();
  const double width = 2.0 * arr.half_length_m / ctx.env.camera().focal_length_m * range;
  const double spacing = width * (1.0 - spec.strip_overlap);

  const GeographicLib::AzimuthalEquidistant proj(GeographicLib::Geodesic(earth.a_m(), earth.f()));
  std::vector<Pt> poly;
  for (const LatLonDeg& p : spec.polygon_deg) {
    double x = 0, y = 0, azi = 0, rk = 0;
    proj.Forward(lat0, lon0, p.lat_deg, p.lon_deg, x, y, azi, rk);
    const Eigen::Vector2d en(x, y);
    poly.emplace_back(en.dot(along), en.dot(right));
  }
  double cmin = 1e300, cmax = -1e300;
  for (const Pt& p : poly) cmin = std::min(cmin, p.y()), cmax = std::max(cmax, p.y());
  // 5% of a strip's width beyond the polygon on both sides: the swath is computed at the
  // centroid's range, and the polygon's edge must not lie on a swath's very edge.
  cmin -= 0.05 * width;
  cmax += 0.05 * width;
  if (!((cmax - cmin) / spacing <= kMaxAreaStrips))  // README, Limits
    throw InputError("the area is " + std::to_string((cmax - cmin) / 1e3) + " km across the track and a strip " +
                     std::to_string(spacing / 1e3) + " km apart from the next: more than " +
                     std::to_string(static_cast<int>(kMaxAreaStrips)) + " strips (README, Limits)");
  const int n = 1 + std::max(0, static_cast<int>(std::ceil((cmax - cmin - width) / spacing - 1e-9)));
  const double cmid = 0.5 * (cmin + cmax);
  std::vector<StripPlan> out;
  for (int i = 0; i < n; ++i) {
    const double c = cmid + (i - 0.5 * (n - 1)) * spacing;
    const std::vector<Pt> band = clip(clip(poly, c + 0.5 * width, 1.0), c - 0.5 * width, -1.0);
    if (band.empty()) continue;
    double amin = 1e300, amax = -1e300;
    for (const Pt& p : band) amin = std::min(amin, p.x()), amax = std::max(amax, p.x());
    amin -= 1000.0;
    amax += 1000.0;
    auto toLatLon = [&](double a) {
      const Eigen::Vector2d en = a * along + c * right;
      double lat = 0, lon = 0, azi = 0, rk = 0;
      proj.Reverse(lat0, lon0, en.x(), en.y(), lat, lon, azi, rk);
      return LatLonDeg{lat, lon};
    };
    out.push_back({toLatLon(amin), toLatLon(amax), width});
  }
  return out;
}

std::vector<RouteGuidance> buildAreaStrips(const SegmentContext& ctx, int k) {
  const RouteSpec& spec = ctx.mission.routes.at(k);
  double tc = 0.0;
  const std::vector<StripPlan> strips = planStrips(ctx, k, &tc);
  const Ellipsoid& earth = ctx.env.ellipsoid();
  auto curve = [&](const StripPlan& s, bool reversed) {
    const LatLonDeg& a = reversed ? s.to : s.from;
    const LatLonDeg& b = reversed ? s.from : s.to;
    return std::make_shared<GeodesicRoute>(earth, a.lat_deg * kDegToRad, a.lon_deg * kDegToRad,
                                           b.lat_deg * kDegToRad, b.lon_deg * kDegToRad,
                                           spec.height_m);
  };
  const double end_limit = spec.start_s + spec.duration_s.value_or(kDefaultAreaWindow_s);
  // The imaging is centred on the closest approach: strips at ~ rho V* / f ground speed, slews
  // first guessed at 30 s, then as long as the last attempt's slews took.
  const Camera& cam = ctx.env.camera();
  const double ground_speed = cam.image_speed_m_s * (ctx.env.at(tc).ecef.r_m.norm() - earth.a_m()) /
                              cam.focal_length_m;
  double strips_s = 0.0;
  for (const StripPlan& s : strips) strips_s += curve(s, false)->length_m() / ground_speed;
  double slew_s = 30.0, t_first = -1e300;
  std::string failure;
  for (int attempt = 0; attempt < 5; ++attempt) {
    const double t_try = std::max(spec.start_s, tc - 0.5 * (strips_s + slew_s * (strips.size() - 1)));
    if (std::abs(t_try - t_first) < 1.0) break;
    t_first = t_try;
    std::vector<RouteGuidance> out;
    try {
      out.push_back(buildPathSegment(ctx, k, curve(strips[0], false), t_first, end_limit - t_first));
    } catch (const NoSolutionError& e) {
      failure = std::string("strip 0: ") + e.what();
      continue;
    }
    size_t i = 1;
    for (; i < strips.size(); ++i) {
      // Both directions (flying a strip backwards turns the yaw by 180 deg); the earlier end wins.
      std::vector<RouteGuidance> best;
      for (bool rev : {false, true}) {
        std::vector<RouteGuidance> trial{out.back()};
        auto c = curve(strips[i], rev);
        const bool ok = appendAfterSlew(ctx, trial, [&](double t0) {
          if (t0 >= end_limit) throw NoSolutionError("past the route's window");
          return buildPathSegment(ctx, k, c, t0, end_limit - t0);
        });
        if (ok && trial.back().t1_s < end_limit - 1e-6 && (best.empty() || trial.back().t1_s < best.back().t1_s))
          best = std::move(trial);
      }
      if (best.empty()) break;
      out.push_back(std::move(best[1]));
      out.push_back(std::move(best[2]));
    }
    if (i == strips.size()) return out;
    double slews = 0.0;
    int n_slews = 0;
    for (const RouteGuidance& r : out)
      if (r.route_index < 0) slews += r.t1_s - r.t0_s, ++n_slews;
    slew_s = n_slews ? 1.2 * slews / n_slews : 2.0 * slew_s;
    std::ostringstream msg;
    msg << "strip " << i << " of " << strips.size() << " cannot be imaged after strip " << i - 1
        << ", which ends at t = " << out.back().t1_s << " s";
    failure = msg.str();
  }
  std::ostringstream msg;
  msg << failure << " (window " << spec.start_s << " s to " << end_limit << " s, strips "
      << strips.front().width_m << " m wide, slews of ~" << slew_s
      << " s between them: a longer duration_s or a smaller area may help)";
  throw NoSolutionError(msg.str());
}

}  // namespace vizir
