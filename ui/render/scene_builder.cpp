#include "ui/render/scene_builder.hpp"

#include "core/util/errors.hpp"

#include <algorithm>
#include <cmath>

#include "core/earth/constants.hpp"
#include "core/earth/sun.hpp"
#include "core/frames/eci_ecef.hpp"
#include "core/imaging/sight.hpp"
#include "core/mission/mission_names.hpp"
#include "core/simulation/plan_reference.hpp"
#include "core/replay/replay_discrepancy.hpp"
#include "core/time/utc_time.hpp"

namespace vizir::render {
namespace {

Eigen::Vector3d lifted(const Eigen::Vector3d& p, double lift_m) {
  return p + p.normalized() * lift_m;
}

// Camera looking at the nadir, +X (the image motion direction) along the velocity.
Eigen::Quaterniond nadirCamFromEci(const StateEci& s) {
  const Eigen::Vector3d z = -s.r_m.normalized();
  const Eigen::Vector3d x = (s.v_m_s - s.v_m_s.dot(z) * z).normalized();
  Eigen::Matrix3d R_cam_from_eci;
  R_cam_from_eci.row(0) = x;
  R_cam_from_eci.row(1) = z.cross(x);
  R_cam_from_eci.row(2) = z;
  return Eigen::Quaterniond(R_cam_from_eci).normalized();
}

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

CameraPose poseOf(const GuidanceSample& g) {
  return {g.ecef.r_m, g.ecef.v_m_s, g.q_cam_from_ecef.toRotationMatrix(), g.w_cam_ecef_rad_s};
}

}  // namespace

Rgb smearColour(double smear_px, double scale) {
  const float u = static_cast<float>(std::clamp(std::abs(smear_px) / scale, 0.0, 1.0));
  return u < 0.5f ? Rgb{2 * u, 0.85f, 0.1f} : Rgb{1.0f, 0.85f * (2 - 2 * u), 0.1f};
}

std::optional<GuidanceSample> simulatedSampleAt(const RouteSimulation& sim, double t_s) {
  const auto& rows = sim.rows;
  if (rows.empty() || t_s < rows.front().actual.t_s || t_s > rows.back().actual.t_s)
    return std::nullopt;
  const auto it = std::lower_bound(rows.begin(), rows.end(), t_s,
                                   [](const SimRow& r, double t) { return r.actual.t_s < t; });
  if (it == rows.begin()) return rows.front().actual;
  const GuidanceSample& a = std::prev(it)->actual;
  const GuidanceSample& b = it->actual;
  const double u = (t_s - a.t_s) / std::max(b.t_s - a.t_s, 1e-12);
  GuidanceSample g = u < 0.5 ? a : b;  // discrete fields (route, target, residuals) from the nearer
  g.t_s = t_s;
  g.eci.r_m = a.eci.r_m + u * (b.eci.r_m - a.eci.r_m);
  g.eci.v_m_s = a.eci.v_m_s + u * (b.eci.v_m_s - a.eci.v_m_s);
  g.ecef.r_m = a.ecef.r_m + u * (b.ecef.r_m - a.ecef.r_m);
  g.ecef.v_m_s = a.ecef.v_m_s + u * (b.ecef.v_m_s - a.ecef.v_m_s);
  g.q_cam_from_eci = a.q_cam_from_eci.slerp(u, b.q_cam_from_eci);
  g.q_cam_from_ecef = a.q_cam_from_ecef.slerp(u, b.q_cam_from_ecef);
  g.w_cam_ecef_rad_s = a.w_cam_ecef_rad_s + u * (b.w_cam_ecef_rad_s - a.w_cam_ecef_rad_s);
  g.w_cam_eci_rad_s = a.w_cam_eci_rad_s + u * (b.w_cam_eci_rad_s - a.w_cam_eci_rad_s);
  return g;
}

namespace {
std::vector<SceneStretch> stretchesOf(const std::shared_ptr<const GuidancePlan>& plan) {
  std::vector<SceneStretch> out;
  for (const RouteGuidance& r : plan->routes()) out.push_back({plan, &r, nullptr});
  return out;
}
}  // namespace

SceneBuilder::SceneBuilder(const Mission& mission, std::shared_ptr<const GuidancePlan> plan,
                           double t0_s, double t1_s, SceneOptions options)
    : SceneBuilder(mission, stretchesOf(plan), t0_s, t1_s, options) {}

SceneBuilder::SceneBuilder(const Mission& mission, std::vector<SceneStretch> stretches,
                           double t0_s, double t1_s, SceneOptions options)
    : mission_(mission), stretches_(std::move(stretches)), options_(options),
      q_cam_from_body_(cameraFromBody(mission.camera)) {
  std::sort(stretches_.begin(), stretches_.end(), [](const SceneStretch& a, const SceneStretch& b) {
    return a.guidance->t0_s < b.guidance->t0_s;
  });
  // The orbit's period from any state on it: a plan's own (inside its span), else a probe.
  const double t_probe = std::max(t0_s, 0.0);
  const StateEci s0 =
      stretches_.empty()
          ? GuidanceEnvironment(mission, t_probe, t_probe + 1.0).at(t_probe).eci
          : stretches_.front().plan->environment().at(stretches_.front().guidance->t0_s).eci;
  const double a = 1.0 / (2.0 / s0.r_m.norm() - s0.v_m_s.squaredNorm() / kEarthMu_m3_s2);
  period_s_ = 2.0 * kPi * std::sqrt(a * a * a / kEarthMu_m3_s2);
  const double lo = t0_s - period_s_ / 2 - 1.0, hi = t1_s + period_s_ / 2 + 1.0;
  env_ = std::make_unique<GuidanceEnvironment>(mission, lo, hi);
  const Rgb route_colour{0.2f, 0.8f, 1.0f};
  for (const SceneStretch& st : stretches_) {
    const RouteGuidance& r = *st.guidance;
    if (r.route_index < 0) continue;  // a slew: no ground route
    GroundPolyline line;
    line.colour = route_colour;
    const int n = std::max(2, static_cast<int>((r.t1_s - r.t0_s) / 1.0));
    for (int i = 0; i <= n; ++i) {
      const GuidanceSample g = st.plan->sample(r, r.t0_s + (r.t1_s - r.t0_s) * i / n);
      if (g.range_m > 0)
        line.points_ecef_m.push_back(
            lifted(env_->ellipsoid().toEcef_m(g.target), options_.line_lift_m));
    }
    routes_.push_back(std::move(line));
  }
}

const SceneStretch* SceneBuilder::activeStretch(double t_s) const {
  for (const SceneStretch& st : stretches_)
    if (t_s >= st.guidance->t0_s && t_s <= st.guidance->t1_s) return &st;
  return nullptr;
}

void SceneBuilder::addCamera(SceneState& s, const GuidanceSample& g, int reference_array,
                             double height_m) const {
  const Camera& cam = env_->camera();
  const CameraPose pose = poseOf(g);
  const double hx = 0.5 * cam.tdi_stages * cam.pixel_m;  // the TDI working area's half height
  const int n = std::max(2, options_.footprint_edge_samples);
  for (size_t k = 0; k < cam.arrays.size(); ++k) {
    const DetectorArray& a = cam.arrays[k];
    GroundPolyline poly;
    poly.closed = true;
    poly.colour = static_cast<int>(k) == reference_array ? Rgb{1.0f, 1.0f, 0.2f}
                                                         : Rgb{1.0f, 0.5f, 1.0f};
    auto add = [&](double x, double z) {
      const auto sight = sightAt(env_->ellipsoid(), pose, {x, z}, cam.focal_length_m, height_m);
      if (sight) poly.points_ecef_m.push_back(lifted(sight->point_ecef_m, options_.line_lift_m));
    };
    for (int i = 0; i <= n; ++i) add(a.centre.x_m - hx, a.left().z_m + 2 * a.half_length_m * i / n);
    for (int i = n; i >= 0; --i) add(a.centre.x_m + hx, a.left().z_m + 2 * a.half_length_m * i / n);
    if (poly.points_ecef_m.size() >= 3) s.footprints.push_back(std::move(poly));
  }
}

void SceneBuilder::addGuidanceSwath(SceneState& s, const SceneStretch& st, double t_s) const {
  const RouteGuidance& r = *st.guidance;
  const Camera& cam = env_->camera();
  const DetectorArray& a = cam.arrays.at(r.reference_array);
  const int n = static_cast<int>((t_s - r.t0_s) / options_.swath_step_s);
  for (int i = 0; i <= n + 1; ++i) {
    const double t = i <= n ? r.t0_s + i * options_.swath_step_s : t_s;
    const GuidanceSample g = st.plan->sample(r, t);
    const CameraPose pose = poseOf(g);
    const auto l = sightAt(env_->ellipsoid(), pose, a.left(), cam.focal_length_m, r.height_m);
    const auto rr = sightAt(env_->ellipsoid(), pose, a.right(), cam.focal_length_m, r.height_m);
    if (!l || !rr || std::isnan(g.smear_max_px)) continue;
    s.swath.left_ecef_m.push_back(lifted(l->point_ecef_m, options_.line_lift_m * 0.5));
    s.swath.right_ecef_m.push_back(lifted(rr->point_ecef_m, options_.line_lift_m * 0.5));
    s.swath.smear_px.push_back(g.smear_max_px);
  }
}

void SceneBuilder::addSimulatedSwath(SceneState& s, const RouteSimulation& sim, int reference_array,
                                     double height_m, double t_s) const {
  const Camera& cam = env_->camera();
  const DetectorArray& a = cam.arrays.at(reference_array);
  double next_t = -1e300;
  for (const SimRow& row : sim.rows) {
    if (row.actual.t_s > t_s) break;
    if (row.actual.t_s < next_t) continue;  // thin the rows to the swath step
    next_t = row.actual.t_s + options_.swath_step_s;
    const CameraPose pose = poseOf(row.actual);
    const auto l = sightAt(env_->ellipsoid(), pose, a.left(), cam.focal_length_m, height_m);
    const auto r = sightAt(env_->ellipsoid(), pose, a.right(), cam.focal_length_m, height_m);
    if (!l || !r || std::isnan(row.actual.smear_max_px)) continue;
    s.swath.left_ecef_m.push_back(lifted(l->point_ecef_m, options_.line_lift_m * 0.5));
    s.swath.right_ecef_m.push_back(lifted(r->point_ecef_m, options_.line_lift_m * 0.5));
    s.swath.smear_px.push_back(row.actual.smear_max_px);
  }
}

void SceneBuilder::addBoresight(SceneState& s, const Eigen::Matrix3d& R_ecef_from_eci,
                                const Eigen::Vector3d& r_ecef_m) const {
  const Eigen::Vector3d bore_ecef = R_ecef_from_eci * s.boresightEci();
  const RayIntersection hit = intersectRay(env_->ellipsoid(), r_ecef_m, bore_ecef, 0.0);
  if (hit.hit == RayHit::Hit) {
    s.boresight_hits = true;
    s.boresight_ground_ecef_m = hit.point_ecef_m;
  }
}

SceneState SceneBuilder::base(double t_s, const SpacecraftSample& sc) const {
  SceneState s;
  s.t_s = t_s;
  s.sun_eci = sunDirectionEci(env_->clock().tt(t_s)).normalized();
  s.R_eci_from_ecef = sc.R_ecef_from_eci.transpose();
  s.earth_a_m = env_->ellipsoid().a_m();
  s.earth_b_m = env_->ellipsoid().b_m();
  s.sat_r_eci_m = sc.eci.r_m;
  s.sat_v_eci_m_s = sc.eci.v_m_s;
  s.q_cam_from_eci = nadirCamFromEci(sc.eci);
  s.routes = routes_;
  const int n = std::max(8, options_.orbit_samples);
  s.ground_track.colour = {1.0f, 0.55f, 0.1f};
  // One period centred on t_s, within the ephemeris's span (an ephemeris file covers its own).
  const Ephemeris& eph = env_->ephemeris();
  const double a = std::max(t_s - period_s_ / 2, eph.validFrom_s());
  const double b = std::min(t_s + period_s_ / 2, eph.validTo_s());
  for (int i = 0; i <= n && a < b; ++i) {
    SpacecraftSample o;
    try {
      o = env_->at(a + (b - a) * double(i) / n);
    } catch (const InputError&) {  // a TLE that SGP4 cannot propagate there (decay)
      continue;
    }
    s.orbit_eci_m.push_back(o.eci.r_m);
    const Geodetic sub = env_->ellipsoid().toGeodetic(o.ecef.r_m);
    s.ground_track.points_ecef_m.push_back(lifted(
        env_->ellipsoid().toEcef_m({sub.lat_rad, sub.lon_rad, 0.0}), options_.line_lift_m));
  }
  s.overlay.push_back(formatUtcIso8601(env_->clock().utc(t_s)) + fmt("   t = %.1f s", t_s));
  return s;
}

SceneState SceneBuilder::at(double t_s, SceneDrive drive) const {
  const SpacecraftSample sc = env_->at(t_s);
  SceneState s = base(t_s, sc);
  const SceneStretch* st = activeStretch(t_s);
  if (!st) {
    s.overlay.push_back("between routes: nadir attitude");
    addBoresight(s, sc.R_ecef_from_eci, sc.ecef.r_m);
    return s;
  }
  const RouteGuidance& r = *st->guidance;
  std::optional<GuidanceSample> simulated;
  if (drive == SceneDrive::Simulation && st->simulation)
    simulated = simulatedSampleAt(*st->simulation, t_s);
  const GuidanceSample g = simulated ? *simulated : st->plan->sample(r, t_s);
  s.guided = true;
  s.q_cam_from_eci = g.q_cam_from_eci;
  if (r.route_index < 0) {  // a slew between routes: attitude only
    s.overlay.push_back(simulated ? "slew to the next route (closed loop)" : "slew to the next route");
  } else {
    addCamera(s, g, r.reference_array, r.height_m);
    if (simulated) addSimulatedSwath(s, *st->simulation, r.reference_array, r.height_m, t_s);
    else addGuidanceSwath(s, *st, t_s);
    const LawKind law = mission_.routes.at(r.route_index).law;
    s.overlay.push_back("route " + std::to_string(r.route_index) + " '" + r.name + "', law " +
                        toString(law) + (simulated ? ", closed loop" : ""));
    if (drive == SceneDrive::Simulation && !simulated) s.overlay.back() += " (not simulated: guidance)";
    s.overlay.push_back(fmt("off-nadir %.2f deg   roll %.2f  pitch %.2f deg",
                            g.off_nadir_rad * kRadToDeg, g.angles.roll_rad * kRadToDeg,
                            g.angles.pitch_rad * kRadToDeg));
    s.overlay.push_back(fmt("residual IMV centre %.3g / %.3g mm/s, smear %.3f px",
                            g.residual_centre.vx_m_s * 1e3, g.residual_centre.vz_m_s * 1e3,
                            g.smear_max_px));
  }
  addBoresight(s, sc.R_ecef_from_eci, sc.ecef.r_m);
  return s;
}

SceneState SceneBuilder::atTelemetry(const ReplaySample& tm) const {
  const SpacecraftSample sc = env_->at(tm.t_s);
  SceneState s = base(tm.t_s, sc);
  s.overlay.push_back("telemetry");
  StateEci eci = sc.eci;
  if (tm.has_position) {
    eci = tm.eci;
    s.sat_r_eci_m = eci.r_m;
    s.sat_v_eci_m_s = eci.v_m_s;
  } else {
    s.overlay.back() += tm.gap ? ", position: gap (plan shown)" : ", no position (plan shown)";
  }
  if (!tm.has_attitude) {
    s.q_cam_from_eci = nadirCamFromEci(eci);
    s.overlay.back() += tm.gap ? ", attitude: gap (nadir shown)" : ", no attitude (nadir shown)";
    addBoresight(s, sc.R_ecef_from_eci, sc.R_ecef_from_eci * eci.r_m);
    return s;
  }
  GuidanceSample g;  // the telemetered camera state, as the footprint code reads it
  g.t_s = tm.t_s;
  g.eci = eci;
  g.ecef = eciToEcef(eci, sc.R_ecef_from_eci);
  g.q_cam_from_eci = (q_cam_from_body_ * tm.attitude.q_body_from_eci).normalized();
  g.q_cam_from_ecef =
      (g.q_cam_from_eci * Eigen::Quaterniond(sc.R_ecef_from_eci.transpose())).normalized();
  s.guided = true;
  s.q_cam_from_eci = g.q_cam_from_eci;
  const SceneStretch* st = activeStretch(tm.t_s);
  addCamera(s, g, st ? st->guidance->reference_array : 0, st ? st->guidance->height_m : 0.0);
  if (st) {  // how far the telemetry is from the plan (core/replay/replay_discrepancy.hpp)
    const Discrepancy d =
        discrepancyAgainst(tm, st->plan->sample(*st->guidance, tm.t_s), q_cam_from_body_);
    s.overlay.push_back(fmt("vs plan: attitude %.4f deg, rate %.4f deg/s", d.attitude_angle_rad * kRadToDeg,
                            d.rate_difference_rad_s * kRadToDeg));
    if (d.has_position) s.overlay.back() += fmt(", position %.1f m", d.position_difference_m);
  }
  addBoresight(s, sc.R_ecef_from_eci, g.ecef.r_m);
  return s;
}

}  // namespace vizir::render
