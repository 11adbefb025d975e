#include "core/guidance/path_segments.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/control/error_bounds.hpp"
#include "core/earth/constants.hpp"
#include "core/guidance/area_strips.hpp"
#include "core/guidance/optimal/optimal_path_law.hpp"
#include "core/guidance/route_following_law.hpp"
#include "core/guidance/stereo_pair.hpp"
#include "core/route/geodesic_route.hpp"
#include "core/route/route_curvature.hpp"
#include "core/route/spline_route.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

SlewEnd endOf(const RouteGuidance& r) { return {r.t1_s, r.track.at(r.t1_s)}; }

SlewEnd startOf(const RouteGuidance& r) { return {r.t0_s, r.track.at(r.t0_s)}; }

}  // namespace

RouteGuidance buildPathSegment(const SegmentContext& ctx, int route_index,
                               std::shared_ptr<const RouteCurve> curve, double t0_s,
                               double max_duration_s) {
  const RouteSpec& spec = ctx.mission.routes.at(route_index);
  RouteGuidance rg;
  rg.route_index = route_index;
  rg.name = spec.name;
  rg.reference_array = spec.reference_array;
  rg.t0_s = t0_s;
  const double off_nadir = ctx.mission.spacecraft.max_off_nadir_deg * kDegToRad;
  // route_following (000 §2) or optimal: the same centre line and speed, the yaw minimising
  // the reference array's edge residuals (002 eq 5.1).
  const PathLaw law = makePathLaw(ctx.env, *curve, t0_s, max_duration_s, off_nadir, spec.law,
                                  spec.reference_array, curve->height_m());
  rg.t1_s = law.pointing->endTime_s();
  rg.curve = curve;
  rg.height_m = curve->height_m();
  rg.law = law.law;
  rg.track = sampleLaw(*law.law, rg.t0_s, rg.t1_s, ctx.node_step_s);
  return rg;
}

RouteGuidance buildSlew(const SegmentContext& ctx, const RouteGuidance& a, const RouteGuidance& b) {
  RouteGuidance rg;
  rg.route_index = -1;
  rg.name = "slew";
  rg.t0_s = a.t1_s;
  rg.t1_s = b.t0_s;
  rg.reference_array = a.reference_array;
  const Slew slew = planSlew(ctx.env, endOf(a), startOf(b), ctx.limits);
  rg.track = slew.track(ctx.node_step_s);
  return rg;
}

bool appendAfterSlew(const SegmentContext& ctx, std::vector<RouteGuidance>& out,
                     const SegmentFactory& next) {
  const RouteGuidance& last = out.back();
  double gap = 10.0;
  for (int it = 0; it < 12; ++it) {
    RouteGuidance seg;
    try {
      seg = next(last.t1_s + gap);
    } catch (const NoSolutionError&) {
      if (it >= 3) return false;
      gap *= 1.5;
      continue;
    }
    const Slew slew(ctx.env, endOf(last), startOf(seg));
    if (slew.peaks(ctx.limits).within(ctx.limits)) {
      RouteGuidance s = buildSlew(ctx, last, seg);
      out.push_back(std::move(s));
      out.push_back(std::move(seg));
      return true;
    }
    gap = std::max(gap * 1.2, 1.05 * minimumSlewDuration_s(ctx.env, endOf(last), startOf(seg), ctx.limits));
  }
  return false;
}

std::vector<RouteGuidance> buildLegs(const SegmentContext& ctx, int k) {
  const RouteSpec& spec = ctx.mission.routes.at(k);
  const Ellipsoid& earth = ctx.env.ellipsoid();
  auto leg = [&](size_t i) {
    const LatLonDeg& a = spec.points_deg[i];
    const LatLonDeg& b = spec.points_deg[i + 1];
    return std::make_shared<GeodesicRoute>(earth, a.lat_deg * kDegToRad, a.lon_deg * kDegToRad,
                                           b.lat_deg * kDegToRad, b.lon_deg * kDegToRad,
                                           spec.height_m);
  };
  const double end_limit = spec.start_s + spec.duration_s.value_or(1e9);
  std::vector<RouteGuidance> out{buildPathSegment(ctx, k, leg(0), spec.start_s, end_limit - spec.start_s)};
  for (size_t i = 1; i + 1 < spec.points_deg.size(); ++i) {
    if (out.back().t1_s >= end_limit - 1e-9) break;
    auto curve = leg(i);
    const bool ok = appendAfterSlew(ctx, out, [&](double t0) {
      return buildPathSegment(ctx, k, curve, t0, std::max(1e-3, end_limit - t0));
    });
    if (!ok) {
      std::ostringstream msg;
      msg << "leg " << i << " (points " << i << " to " << i + 1
          << ") cannot be imaged after the slew from leg " << i - 1 << ", which ends at t = "
          << out.back().t1_s << " s";
      throw NoSolutionError(msg.str());
    }
    if (out.back().t0_s >= end_limit) throw InputError("duration_s ends the route before leg " + std::to_string(i));
  }
  return out;
}

std::vector<RouteGuidance> buildCurve(const SegmentContext& ctx, int k) {
  const RouteSpec& spec = ctx.mission.routes.at(k);
  const Mission& m = ctx.mission;
  auto curve = SplineRoute::fromDegrees(ctx.env.ellipsoid(), spec.points_deg, spec.height_m);
  // 000 eq 12, with rho the spacecraft's height over the route's start (its nearest sight).
  const double rho = curvatureRange_m(ctx.env.at(spec.start_s).ecef.r_m, curve->point_ecef_m(0.0));
  const double limit = routeCurvatureLimit_1_m(m.camera.focal_length_m,
                                               m.camera.image_speed_mm_s * 1e-3, rho,
                                               ctx.limits.max_torque_N_m, ctx.limits.inertia_kg_m2);
  // Eq 12 is, in the seed's words, a rough estimate that defines a class of routes that can
  // certainly be imaged: beyond it the route is warned about, not refused (what refuses it is
  // the torque and rate its guidance needs, core/planning).
  const CurvatureReport report = routeCurvature(*curve, ctx.env.ellipsoid());
  RouteGuidance rg = buildPathSegment(ctx, k, curve, spec.start_s, spec.duration_s.value_or(1e9));
  rg.max_curvature_1_m = report.max_curvature_1_m;
  rg.curvature_limit_1_m = limit;
  if (report.max_curvature_1_m > limit) {
    std::ostringstream msg;
    msg.precision(3);
    msg << "the route bends more than 000 eq 12's estimate of what can certainly be imaged: "
        << "curvature " << report.max_curvature_1_m << " 1/m at lat " << report.at.lat_rad * kRadToDeg
        << " deg, lon " << report.at.lon_rad * kRadToDeg << " deg (" << report.at_arc_length_m
        << " m along it), limit " << limit << " 1/m";
    rg.warnings.push_back(msg.str());
  }
  return {rg};
}

std::vector<RouteGuidance> joinRoutesWithSlews(const SegmentContext& ctx,
                                               std::vector<std::vector<RouteGuidance>> routes,
                                               const std::function<std::string(int)>& label,
                                               std::vector<RouteFailure>* failures) {
  std::stable_sort(routes.begin(), routes.end(),
                   [](const auto& a, const auto& b) { return a.front().t0_s < b.front().t0_s; });
  std::vector<RouteGuidance> out;
  for (auto& r : routes) {
    if (!out.empty()) {
      const RouteGuidance& last = out.back();
      const RouteGuidance& next = r.front();
      const std::string names = label(last.route_index) + " and " + label(next.route_index);
      std::string problem;
      if (next.t0_s <= last.t1_s) {
        std::ostringstream msg;
        msg << names << " overlap in time: the first ends at t = " << last.t1_s
            << " s, the second starts at t = " << next.t0_s << " s";
        problem = msg.str();
      } else {
        try {
          out.push_back(buildSlew(ctx, last, next));
        } catch (const InputError& e) {
          problem = "no slew between " + names + ": " + e.what();
        }
      }
      if (!problem.empty()) {
        if (!failures) throw InputError(problem);
        failures->push_back({next.route_index, label(next.route_index) + ": " + problem, false});
        continue;
      }
    }
    for (auto& seg : r) out.push_back(std::move(seg));
  }
  return out;
}

bool isSegmentedRoute(const RouteSpec& spec) {
  return spec.kind == RouteKind::Curve || spec.kind == RouteKind::Area ||
         spec.kind == RouteKind::Stereo ||
         (spec.kind == RouteKind::Orthodromic && spec.points_deg.size() > 2);
}

std::vector<RouteGuidance> buildSegmentedRoute(const SegmentContext& ctx, int k) {
  switch (ctx.mission.routes.at(k).kind) {
    case RouteKind::Curve: return buildCurve(ctx, k);
    case RouteKind::Area: return buildAreaStrips(ctx, k);
    case RouteKind::Stereo: return buildStereoPair(ctx, k);
    default: return buildLegs(ctx, k);
  }
}

double segmentedRouteEndBound_s(const RouteSpec& spec, double path_bound_s) {
  switch (spec.kind) {
    case RouteKind::Area: return spec.start_s + spec.duration_s.value_or(kDefaultAreaWindow_s) + 60.0;
    case RouteKind::Stereo: return spec.start_s + spec.duration_s.value_or(kDefaultStereoWindow_s) + 60.0;
    case RouteKind::Orthodromic:
      // Legs and the slews between them: each slew shorter than 600 s.
      return path_bound_s + 600.0 * static_cast<double>(spec.points_deg.size());
    default: return path_bound_s;
  }
}

}  // namespace vizir
