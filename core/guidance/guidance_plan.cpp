#include "core/guidance/guidance_plan.hpp"

#include <algorithm>
#include <cmath>

#include "core/earth/constants.hpp"
#include "core/earth/ray_ellipsoid.hpp"
#include "core/frames/eci_ecef.hpp"
#include "core/guidance/alignment_law.hpp"
#include "core/guidance/inertial_attitude.hpp"
#include "core/guidance/optimal/optimal_path_law.hpp"
#include "core/guidance/optimal/optimal_track_law.hpp"
#include "core/guidance/path_segments.hpp"
#include "core/guidance/route_following_law.hpp"
#include "core/guidance/zero_pitch_law.hpp"
#include "core/imaging/image_quality.hpp"
#include "core/imaging/sight.hpp"
#include "core/route/geodesic_route.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

std::string routeLabel(const Mission& m, int k) {
  const std::string& name = m.routes[k].name;
  return "/routes/" + std::to_string(k) + (name.empty() ? "" : " ('" + name + "')");
}

// Upper bound of a path route's duration: ds/dt >= V* h / f with h >= 150 km (the lowest
// altitude a scenario may have), so t <= L f / (V* 150 km).
double pathDurationBound_s(const Mission& m, const Ellipsoid& earth, const RouteSpec& r) {
  double length = 0.0;
  GeographicLib::Geodesic g(earth.a_m(), earth.f());
  for (size_t i = 1; i < r.points_deg.size(); ++i) {
    double s12 = 0;
    g.Inverse(r.points_deg[i - 1].lat_deg, r.points_deg[i - 1].lon_deg, r.points_deg[i].lat_deg,
              r.points_deg[i].lon_deg, s12);
    length += s12;
  }
  return length * m.camera.focal_length_m / (m.camera.image_speed_mm_s * 1e-3 * 150e3) + 10.0;
}

double routeEndBound_s(const Mission& m, const Ellipsoid& earth, const RouteSpec& r) {
  if (r.kind == RouteKind::Track) return r.start_s + r.duration_s.value_or(kDefaultTrackDuration_s);
  const double path = r.start_s + std::min(r.duration_s.value_or(1e9), pathDurationBound_s(m, earth, r));
  return isSegmentedRoute(r) ? segmentedRouteEndBound_s(r, path) : path;
}

RouteGuidance buildRoute(const Mission& m, const GuidanceEnvironment& env, int k,
                         double node_step_s) {
  const RouteSpec& spec = m.routes[k];
  RouteGuidance rg;
  rg.route_index = k;
  rg.name = spec.name;
  rg.reference_array = spec.reference_array;
  rg.t0_s = spec.start_s;
  if (spec.kind == RouteKind::Track) {
    rg.t1_s = spec.start_s + spec.duration_s.value_or(kDefaultTrackDuration_s);
    const double pitch = spec.start_pitch_deg * kDegToRad, roll = spec.start_roll_deg * kDegToRad;
    switch (spec.law) {
      case LawKind::ZeroPitch:
        if (spec.start_pitch_deg != 0.0 || spec.start_yaw_deg)
          throw InputError("law zero_pitch holds pitch 0 and sets the yaw itself: "
                           "start_pitch_deg must be 0 and start_yaw_deg absent");
        rg.law = std::make_shared<ZeroPitchLaw>(env, roll, rg.t0_s, rg.t1_s, spec.vertical);
        break;
      case LawKind::RouteFollowing:  // a path law: validation refuses it for tracks
      case LawKind::Alignment: {
        std::optional<double> yaw;
        if (spec.start_yaw_deg) yaw = *spec.start_yaw_deg * kDegToRad;
        const Eigen::Quaterniond q0 =
            trackStartAttitude(env, env.at(rg.t0_s), pitch, roll, yaw, spec.vertical);
        rg.law = std::make_shared<AlignmentLaw>(env, q0, spec.reference_array, rg.t0_s, rg.t1_s);
        break;
      }
      case LawKind::Optimal: {
        // 002 §5's program angles are relative to the geocentric orbital frame (§2.1); the
        // optimum is not defined here about the ellipsoid normal: refused, not ignored.
        if (spec.vertical == VerticalKind::Geodetic)
          throw InputError("law optimal takes its start roll and pitch about the geocentric "
                           "vertical (002 §2.1): vertical 'geodetic' is not supported with it");
        std::optional<double> yaw;
        if (spec.start_yaw_deg) yaw = *spec.start_yaw_deg * kDegToRad;
        rg.law = std::make_shared<OptimalTrackLaw>(env, pitch, roll, yaw, spec.reference_array,
                                                   rg.t0_s, rg.t1_s);
        break;
      }
    }
  } else {
    // A two-point orthodromic route (the others, curve, area and stereo are path_segments.cpp's:
    // isSegmentedRoute), law route_following or optimal (the pairs validation allows).
    const LatLonDeg& a = spec.points_deg[0];
    const LatLonDeg& b = spec.points_deg[1];
    auto curve = std::make_shared<GeodesicRoute>(env.ellipsoid(), a.lat_deg * kDegToRad,
                                                 a.lon_deg * kDegToRad, b.lat_deg * kDegToRad,
                                                 b.lon_deg * kDegToRad, spec.height_m);
    const double max_duration = spec.duration_s.value_or(1e9);
    const double off_nadir = m.spacecraft.max_off_nadir_deg * kDegToRad;
    const PathLaw law = makePathLaw(env, *curve, rg.t0_s, max_duration, off_nadir, spec.law,
                                    spec.reference_array, spec.height_m);
    rg.t1_s = law.pointing->endTime_s();
    if (spec.duration_s && *spec.duration_s > rg.t1_s - rg.t0_s + 1e-6)
      throw InputError("duration_s " + std::to_string(*spec.duration_s) +
                       " s is longer than the route, which is imaged in " +
                       std::to_string(rg.t1_s - rg.t0_s) + " s");
    rg.curve = curve;
    rg.height_m = spec.height_m;
    rg.law = law.law;
  }
  rg.track = sampleLaw(*rg.law, rg.t0_s, rg.t1_s, node_step_s);
  return rg;
}

}  // namespace

std::shared_ptr<const GuidancePlan> GuidancePlan::compute(const Mission& mission,
                                                          const GuidanceOptions& options,
                                                          const Progress& progress) {
  std::vector<RouteFailure> failures;
  auto plan = computeEach(mission, options, progress, failures);
  if (failures.empty()) return plan;
  std::string msg;
  bool no_solution = true;
  for (const RouteFailure& f : failures) {
    msg += (msg.empty() ? "" : "\n") + f.message;
    no_solution = no_solution && f.no_solution;
  }
  if (no_solution) throw NoSolutionError(msg);
  throw InputError(msg);
}

std::shared_ptr<const GuidancePlan> GuidancePlan::computeEach(const Mission& mission,
                                                              const GuidanceOptions& options,
                                                              const Progress& progress,
                                                              std::vector<RouteFailure>& failures) {
  auto plan = std::shared_ptr<GuidancePlan>(new GuidancePlan());
  if (mission.routes.empty()) throw InputError("/routes: the mission has no route to guide");
  if (options.only_route && (*options.only_route < 0 ||
                             *options.only_route >= static_cast<int>(mission.routes.size())))
    throw InputError("--route " + std::to_string(*options.only_route) + ": the mission has " +
                     std::to_string(mission.routes.size()) + " routes");
  const Ellipsoid earth = Ellipsoid::fromKind(mission.ellipsoid);
  double t0 = 1e300, t1 = -1e300;
  auto wanted = [&options](int k) {
    return (!options.only_route || *options.only_route == k) &&
           std::find(options.left_out.begin(), options.left_out.end(), k) == options.left_out.end();
  };
  for (int k = 0; k < static_cast<int>(mission.routes.size()); ++k) {
    if (!wanted(k)) continue;
    t0 = std::min(t0, mission.routes[k].start_s);
    t1 = std::max(t1, routeEndBound_s(mission, earth, mission.routes[k]));
  }
  failures.clear();
  if (t0 > t1) return nullptr;  // every route left out
  plan->env_ = std::make_unique<GuidanceEnvironment>(mission, std::max(0.0, t0 - 120.0), t1 + 120.0);
  const int n = static_cast<int>(mission.routes.size());
  const SegmentContext ctx{mission, *plan->env_, options.node_step_s, SlewLimits::fromMission(mission)};
  std::vector<std::vector<RouteGuidance>> built;
  for (int k = 0; k < n; ++k) {
    if (!wanted(k)) continue;
    progress(double(k) / n, "guidance of " + routeLabel(mission, k));
    try {
      std::vector<RouteGuidance> route =
          isSegmentedRoute(mission.routes[k])
              ? buildSegmentedRoute(ctx, k)
              : std::vector<RouteGuidance>{buildRoute(mission, *plan->env_, k, options.node_step_s)};
      if (options.check_stretch)
        for (const RouteGuidance& g : route)
          if (g.route_index >= 0) options.check_stretch(*plan, g);
      built.push_back(std::move(route));
    } catch (const NoSolutionError& e) {
      failures.push_back({k, routeLabel(mission, k) + ": " + e.what(), true});
    } catch (const Cancelled&) {
      throw;
    } catch (const InputError& e) {
      failures.push_back({k, routeLabel(mission, k) + ": " + e.what(), false});
    }
  }
  plan->routes_ = built.empty() ? std::vector<RouteGuidance>{}
                                : joinRoutesWithSlews(ctx, std::move(built),
                                                      [&](int k) { return routeLabel(mission, k); },
                                                      &failures);
  std::sort(failures.begin(), failures.end(),
            [](const RouteFailure& a, const RouteFailure& b) { return a.route_index < b.route_index; });
  progress(1.0, "guidance done");
  if (plan->routes_.empty()) return nullptr;
  return plan;
}

std::shared_ptr<const GuidancePlan> GuidancePlan::fromRoutes(std::unique_ptr<GuidanceEnvironment> env,
                                                             std::vector<RouteGuidance> routes) {
  auto plan = std::shared_ptr<GuidancePlan>(new GuidancePlan());
  plan->env_ = std::move(env);
  plan->routes_ = std::move(routes);
  return plan;
}

GuidanceSample GuidancePlan::sample(const RouteGuidance& route, double t_s) const {
  const double t = std::clamp(t_s, route.t0_s, route.t1_s);
  GuidanceSample out;
  out.t_s = t;
  out.route = route.route_index;
  const SpacecraftSample sc = env_->at(t);
  out.eci = sc.eci;
  out.ecef = sc.ecef;
  const AttitudeSample a = route.track.at(t);
  out.q_cam_from_ecef = a.q;
  out.w_cam_ecef_rad_s = a.w_rad_s;
  const Eigen::Matrix3d R_cam_from_ecef = a.q.toRotationMatrix();
  const InertialAttitude inertial = inertialAttitude(a, sc.R_ecef_from_eci);
  out.w_cam_eci_rad_s = inertial.w_cam_eci_rad_s;
  out.eps_cam_eci_rad_s2 = inertial.eps_cam_eci_rad_s2;
  out.q_cam_from_eci = inertial.q_cam_from_eci;
  out.angles = programAnglesFrom(sc.R_orbital_from_eci * sc.R_ecef_from_eci.transpose() *
                                 R_cam_from_ecef.transpose());
  const Ellipsoid& earth = env_->ellipsoid();
  const Eigen::Vector3d bore_ecef = R_cam_from_ecef.row(2).transpose();
  out.off_nadir_rad = std::acos(std::clamp(-bore_ecef.dot(sc.ecef.r_m.normalized()), -1.0, 1.0));
  if (route.curve) {
    const std::optional<GroundTarget> aim = route.law->target(t);
    const Eigen::Vector3d p = aim ? aim->point_ecef_m : route.curve->point_ecef_m(0.0);
    out.target = earth.toGeodetic(p);
    out.range_m = (p - sc.ecef.r_m).norm();
  } else {
    const RayIntersection hit = intersectRay(earth, sc.ecef.r_m, bore_ecef, route.height_m);
    if (hit.hit == RayHit::Hit) {
      out.target = earth.toGeodetic(hit.point_ecef_m);
      out.range_m = hit.range_m;
    }
  }
  const Camera& cam = env_->camera();
  const DetectorArray& arr = cam.arrays.at(route.reference_array);
  const CameraPose pose{sc.ecef.r_m, sc.ecef.v_m_s, R_cam_from_ecef, a.w_rad_s};
  auto residual = [&](const FocalPoint& fp) {
    const auto v = imvAt(earth, pose, fp, cam.focal_length_m, route.height_m);
    if (!v) return ImageVelocity{std::nan(""), std::nan("")};
    return ImageVelocity{v->vx_m_s - cam.image_speed_m_s, v->vz_m_s};
  };
  out.residual_centre = residual(arr.centre);
  out.residual_left = residual(arr.left());
  out.residual_right = residual(arr.right());
  out.line_speed_m_s = commandedLineSpeeds(earth, cam, pose, route.height_m);
  out.line_rate_hz = out.line_speed_m_s[zoneIndex(cam, route.reference_array, centreZone(arr))] / cam.pixel_m;
  out.smear_max_px = imageQuality(earth, cam, pose, route.height_m, out.line_speed_m_s).smear_max_px;
  return out;
}

}  // namespace vizir
