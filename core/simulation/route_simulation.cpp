#include "core/simulation/route_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/earth/ray_ellipsoid.hpp"
#include "core/frames/eci_ecef.hpp"
#include "core/imaging/sight.hpp"
#include "core/simulation/plan_reference.hpp"

namespace vizir {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ImageVelocity minus(const ImageVelocity& a, const ImageVelocity& b) {
  return {a.vx_m_s - b.vx_m_s, a.vz_m_s - b.vz_m_s};
}

// The actual camera state of one closed-loop sample, in guidance.csv's terms.
SimRow actualRow(const GuidancePlan& plan, const RouteGuidance& route, const Eigen::Quaterniond& q_cam_from_body,
                 const ClosedLoopSample& s) {
  const GuidanceEnvironment& env = plan.environment();
  const SpacecraftSample sc = env.at(s.t_s);
  const Eigen::Matrix3d R_cam_from_body = q_cam_from_body.toRotationMatrix();
  SimRow row;
  GuidanceSample& a = row.actual;
  a.t_s = s.t_s;
  a.route = route.route_index;
  a.eci = sc.eci;
  a.ecef = sc.ecef;
  a.q_cam_from_eci = (q_cam_from_body * s.q_body_from_eci).normalized();
  a.q_cam_from_ecef = (a.q_cam_from_eci * Eigen::Quaterniond(sc.R_ecef_from_eci).conjugate()).normalized();
  const Eigen::Matrix3d R_cam_from_ecef = a.q_cam_from_ecef.toRotationMatrix();
  a.w_cam_eci_rad_s = R_cam_from_body * s.w_body_eci_rad_s;
  a.eps_cam_eci_rad_s2 = R_cam_from_body * s.eps_body_eci_rad_s2;
  a.w_cam_ecef_rad_s = a.w_cam_eci_rad_s - R_cam_from_ecef * earthAngularVelocityEcef_rad_s();
  a.angles = programAnglesFrom(sc.R_orbital_from_eci * a.q_cam_from_eci.toRotationMatrix().transpose());
  const Eigen::Vector3d bore_ecef = R_cam_from_ecef.row(2).transpose();
  a.off_nadir_rad = std::acos(std::clamp(-bore_ecef.dot(sc.ecef.r_m.normalized()), -1.0, 1.0));

  const Ellipsoid& earth = env.ellipsoid();
  const Camera& cam = env.camera();
  const GuidanceSample g = plan.sample(route, s.t_s);
  const RayIntersection hit = intersectRay(earth, sc.ecef.r_m, bore_ecef, route.height_m);
  if (hit.hit == RayHit::Hit) {
    a.target = earth.toGeodetic(hit.point_ecef_m);
    a.range_m = hit.range_m;
    row.pointing_error_m = (hit.point_ecef_m - earth.toEcef_m(g.target)).norm();
  } else {
    a.target = {kNaN, kNaN, kNaN};
    a.range_m = kNaN;
    row.pointing_error_m = kNaN;
  }
  const DetectorArray& arr = cam.arrays.at(route.reference_array);
  const CameraPose pose{sc.ecef.r_m, sc.ecef.v_m_s, R_cam_from_ecef, a.w_cam_ecef_rad_s};
  auto residual = [&](const FocalPoint& fp) {
    const auto v = imvAt(earth, pose, fp, cam.focal_length_m, route.height_m);
    if (!v) return ImageVelocity{kNaN, kNaN};
    return ImageVelocity{v->vx_m_s - cam.image_speed_m_s, v->vz_m_s};
  };
  a.residual_centre = residual(arr.centre);
  a.residual_left = residual(arr.left());
  a.residual_right = residual(arr.right());
  row.imv_error_centre = minus(a.residual_centre, g.residual_centre);
  row.imv_error_left = minus(a.residual_left, g.residual_left);
  row.imv_error_right = minus(a.residual_right, g.residual_right);
  double worst = 0.0;
  for (const ImageVelocity& v : {a.residual_centre, a.residual_left, a.residual_right})
    worst = std::max({worst, std::abs(v.vx_m_s), std::abs(v.vz_m_s)});
  row.smear_px = std::isnan(a.residual_centre.vx_m_s) ? kNaN : cam.smear_px(worst);
  row.loop = s;
  return row;
}

void accumulate(SimFigures& f, const SimRow& r, long* missed) {
  if (std::isnan(r.pointing_error_m)) {
    ++*missed;
  } else {
    f.max_pointing_error_m = std::max(f.max_pointing_error_m, r.pointing_error_m);
    for (const ImageVelocity& v : {r.imv_error_centre, r.imv_error_left, r.imv_error_right}) {
      if (std::isnan(v.vx_m_s)) continue;
      f.max_imv_long_error_m_s = std::max(f.max_imv_long_error_m_s, std::abs(v.vx_m_s));
      f.max_imv_trans_error_m_s = std::max(f.max_imv_trans_error_m_s, std::abs(v.vz_m_s));
    }
    if (!std::isnan(r.smear_px)) f.max_smear_px = std::max(f.max_smear_px, r.smear_px);
  }
  const double h = r.loop.wheel_momentum_N_m_s.size() ? r.loop.wheel_momentum_N_m_s.cwiseAbs().maxCoeff() : 0.0;
  f.max_wheel_momentum_N_m_s = std::max(f.max_wheel_momentum_N_m_s, h);
}

}  // namespace

RouteSimulation simulateRoute(const Mission& mission, const GuidancePlan& plan, const RouteGuidance& route,
                              const SimulationOptions& options, const Progress& progress) {
  RouteSimulation out;
  out.route_index = route.route_index;
  out.name = route.name;
  out.t0_s = route.t0_s;
  out.t1_s = route.t1_s;
  out.analysis = analyseRoute(mission, plan, route);
  if (options.check_actuators) checkActuatorsCanFollow(out.analysis, route);

  const Eigen::Quaterniond q_cam_from_body = cameraFromBody(mission.camera);
  ClosedLoopOptions lo;
  lo.initial_attitude_error_deg = options.initial_attitude_error_deg;
  lo.initial_rate_error_deg_s = options.initial_rate_error_deg_s;
  lo.output_step_s = options.output_step_s;
  lo.atmosphere_density_scale = options.atmosphere_density_scale;
  const std::string stage = "simulation of route " + std::to_string(route.route_index);
  lo.progress = [&](double f) {
    if (progress.report) progress.report(0.9 * f, stage);
  };
  lo.cancel = progress.cancel;
  const ClosedLoop loop(mission.spacecraft, mission.controller, mission.disturbances, mission.simulation,
                        routeReference(plan, route, q_cam_from_body), planEnvironment(plan), lo);
  const ClosedLoopResult result = loop.run(route.t0_s, route.t1_s);
  if (result.cancelled) throw Cancelled();

  SimFigures& f = out.figures;
  f.max_attitude_error_rad = result.summary.max_attitude_error_rad;
  f.max_rate_error_rad_s = result.summary.max_rate_error_rad_s;
  f.saturated_fraction = result.summary.saturated_fraction;
  long missed = 0;
  if (options.keep_rows) out.rows.reserve(result.samples.size());
  for (size_t i = 0; i < result.samples.size(); ++i) {
    if (i % 256 == 0) progress(0.9 + 0.1 * double(i) / double(result.samples.size()), stage);
    SimRow row = actualRow(plan, route, q_cam_from_body, result.samples[i]);
    accumulate(f, row, &missed);
    if (options.keep_rows) out.rows.push_back(std::move(row));
  }
  f.boresight_missed_fraction = result.samples.empty() ? 0.0 : double(missed) / double(result.samples.size());
  return out;
}

}  // namespace vizir
