#include "core/simulation/route_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <GeographicLib/Geodesic.hpp>

#include "core/earth/constants.hpp"
#include "core/earth/ray_ellipsoid.hpp"
#include "core/frames/eci_ecef.hpp"
#include "core/imaging/image_quality.hpp"
#include "core/imaging/sight.hpp"
#include "core/mission/mission_limits.hpp"
#include "core/simulation/plan_reference.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ImageVelocity minus(const ImageVelocity& a, const ImageVelocity& b) {
  return {a.vx_m_s - b.vx_m_s, a.vz_m_s - b.vz_m_s};
}

// The actual camera state of one closed-loop sample, in guidance.csv's terms.
SimRow actualRow(const GuidancePlan& plan, const GeographicLib::Geodesic& geodesic, const RouteGuidance& route,
                 const Eigen::Quaterniond& q_cam_from_body, const ClosedLoopSample& s) {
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
    // The guidance has a target on a curve route, or where its boresight hits (range set).
    if (route.curve || g.range_m > 0.0) {
      double s12_m = 0.0;
      geodesic.Inverse(g.target.lat_rad * kRadToDeg, g.target.lon_rad * kRadToDeg, a.target.lat_rad * kRadToDeg,
                       a.target.lon_rad * kRadToDeg, s12_m);
      row.pointing_error_m = s12_m;
    } else {
      row.pointing_error_m = kNaN;
    }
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
  // The camera's line rates are the guidance's (it commands them); the image moves with the
  // actual attitude: image_quality.hpp's one definition of smear.
  a.line_speed_m_s = g.line_speed_m_s;
  a.line_rate_hz = g.line_rate_hz;
  a.smear_max_px = imageQuality(earth, cam, pose, route.height_m, g.line_speed_m_s).smear_max_px;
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
    if (!std::isnan(r.actual.smear_max_px)) f.max_smear_px = std::max(f.max_smear_px, r.actual.smear_max_px);
  }
  const double h = r.loop.wheel_momentum_N_m_s.size() ? r.loop.wheel_momentum_N_m_s.cwiseAbs().maxCoeff() : 0.0;
  f.max_wheel_momentum_N_m_s = std::max(f.max_wheel_momentum_N_m_s, h);
}

// The work limits of core/mission/mission_limits.hpp on the exact span (check estimated it from
// the keys): before any step is taken.
void checkSimulationWork(const Mission& m, double t0_s, double t1_s, const std::optional<double>& output_step_s) {
  const double span = t1_s - t0_s;
  const std::string from = "the closed loop from t = " + std::to_string(t0_s) + " to " + std::to_string(t1_s) + " s";
  if (span / m.simulation.step_s > kMaxSimulationSteps)
    throw InputError("/simulation/step_s: " + from + " at step " + std::to_string(m.simulation.step_s) +
                     " s takes more than " + std::to_string(static_cast<long long>(kMaxSimulationSteps)) +
                     " steps (README, Limits): give a larger step_s");
  const double out_step = output_step_s.value_or(m.controller.period_s);
  if (span / out_step > kMaxSimulationRows)
    throw InputError(std::string(output_step_s ? "option --step" : "/controller/period_s") + ": " + from +
                     " output every " + std::to_string(out_step) + " s keeps more than " +
                     std::to_string(static_cast<long long>(kMaxSimulationRows)) +
                     " rows (README, Limits): give a larger one");
}

// Splits the period [c.t_s, c.t_s + c.duration_s] among the stretches it overlaps.
struct StretchClock {
  double duration_s = 0.0, saturated_s = 0.0;
};

}  // namespace

SimRow simulatedRow(const GuidancePlan& plan, const RouteGuidance& route,
                    const Eigen::Quaterniond& q_cam_from_body, const ClosedLoopSample& sample) {
  const Ellipsoid& earth = plan.environment().ellipsoid();
  return actualRow(plan, GeographicLib::Geodesic(earth.a_m(), earth.f()), route, q_cam_from_body, sample);
}

std::vector<RouteSimulation> simulateStretches(const Mission& mission, const GuidancePlan& plan,
                                               const std::vector<const RouteGuidance*>& stretches,
                                               const SimulationOptions& options, const Progress& progress) {
  if (stretches.empty()) throw InputError("simulation: no route to simulate");
  std::vector<RouteSimulation> out(stretches.size());
  for (size_t i = 0; i < stretches.size(); ++i) {
    const RouteGuidance& r = *stretches[i];
    if (i > 0 && std::abs(r.t0_s - stretches[i - 1]->t1_s) > 1e-6)
      throw InputError("simulation: stretch '" + r.name + "' does not start where the previous one ends");
    RouteSimulation& s = out[i];
    s.route_index = r.route_index;
    s.name = r.name;
    s.t0_s = r.t0_s;
    s.t1_s = r.t1_s;
    if (s.slew()) continue;
    s.analysis = analyseRoute(mission, plan, r);
    if (options.check_actuators) checkActuatorsCanFollow(s.analysis, r, mission.spacecraft.max_rate_deg_s);
  }

  checkSimulationWork(mission, stretches.front()->t0_s, stretches.back()->t1_s, options.output_step_s);

  const Eigen::Quaterniond q_cam_from_body = cameraFromBody(mission.camera);
  std::vector<StretchClock> clocks(stretches.size());
  ClosedLoopOptions lo;
  lo.initial_attitude_error_deg = options.initial_attitude_error_deg;
  lo.initial_rate_error_deg_s = options.initial_rate_error_deg_s;
  lo.output_step_s = options.output_step_s;
  lo.atmosphere_density_scale = options.atmosphere_density_scale;
  const std::string stage = stretches.size() == 1 && !out[0].slew()
                                ? "simulation of route " + std::to_string(out[0].route_index)
                                : std::string("simulation");
  lo.progress.report = [&](double f, const std::string&) {
    if (progress.report) progress.report(0.9 * f, stage);
  };
  lo.progress.cancel = progress.cancel;
  lo.on_control_instant = [&](const ControlInstant& c) {
    size_t i = stretchIndexAt(stretches, c.t_s);
    SimFigures& f = out[i].figures;
    f.max_attitude_error_rad = std::max(f.max_attitude_error_rad, c.attitude_error_rad);
    f.max_rate_error_rad_s = std::max(f.max_rate_error_rad_s, c.rate_error_rad_s);
    const double te = c.t_s + c.duration_s;
    for (; i < stretches.size() && (i == 0 || stretches[i]->t0_s < te); ++i) {
      const double lo_s = i == 0 ? c.t_s : std::max(c.t_s, stretches[i]->t0_s);
      const double hi_s = i + 1 == stretches.size() ? te : std::min(te, stretches[i]->t1_s);
      if (hi_s <= lo_s) continue;
      clocks[i].duration_s += hi_s - lo_s;
      if (c.saturated) clocks[i].saturated_s += hi_s - lo_s;
    }
  };
  const ClosedLoop loop(mission.spacecraft, mission.controller, mission.disturbances, mission.simulation,
                        planReference(plan, stretches, q_cam_from_body), planEnvironment(plan), lo);
  const ClosedLoopResult result = loop.run(stretches.front()->t0_s, stretches.back()->t1_s);

  const Ellipsoid& earth = plan.environment().ellipsoid();
  const GeographicLib::Geodesic geodesic(earth.a_m(), earth.f());
  std::vector<long> missed(stretches.size(), 0), rows(stretches.size(), 0);
  for (size_t k = 0; k < result.samples.size(); ++k) {
    if (k % 256 == 0) progress(0.9 + 0.1 * double(k) / double(result.samples.size()), stage);
    const ClosedLoopSample& sample = result.samples[k];
    const size_t i = stretchIndexAt(stretches, sample.t_s);
    SimRow row = actualRow(plan, geodesic, *stretches[i], q_cam_from_body, sample);
    accumulate(out[i].figures, row, &missed[i]);
    ++rows[i];
    if (options.keep_rows) out[i].rows.push_back(std::move(row));
  }
  for (size_t i = 0; i < out.size(); ++i) {
    SimFigures& f = out[i].figures;
    f.saturated_fraction = clocks[i].duration_s > 0.0 ? clocks[i].saturated_s / clocks[i].duration_s : 0.0;
    f.boresight_missed_fraction = rows[i] > 0 ? double(missed[i]) / double(rows[i]) : 0.0;
  }
  return out;
}

std::vector<RouteSimulation> simulatePlan(const Mission& mission, const GuidancePlan& plan,
                                          const SimulationOptions& options, const Progress& progress) {
  std::vector<const RouteGuidance*> stretches;
  for (const RouteGuidance& r : plan.routes()) stretches.push_back(&r);
  return simulateStretches(mission, plan, stretches, options, progress);
}

RouteSimulation simulateRoute(const Mission& mission, const GuidancePlan& plan, const RouteGuidance& route,
                              const SimulationOptions& options, const Progress& progress) {
  return std::move(simulateStretches(mission, plan, {&route}, options, progress).front());
}

}  // namespace vizir
