#include "core/simulation/route_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/disturbance/disturbance_model.hpp"
#include "core/earth/constants.hpp"
#include "core/earth/ellipsoid_normal.hpp"
#include "core/disturbance/gravity_gradient.hpp"
#include "core/dynamics/eigen_spec.hpp"
#include "core/dynamics/reaction_wheels.hpp"
#include "core/simulation/plan_reference.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

// Geodesic curvature of a ground trace (ECEF points), 1/m: chord turning on the tangent plane.
double maxTraceCurvature_1_m(const Ellipsoid& earth, const std::vector<Eigen::Vector3d>& p) {
  double worst = 0.0;
  for (size_t i = 1; i + 1 < p.size(); ++i) {
    const Geodetic g = earth.toGeodetic(p[i]);
    const Eigen::Vector3d n = ellipsoidNormalEcef(g.lat_rad, g.lon_rad);
    Eigen::Vector3d a = p[i] - p[i - 1], b = p[i + 1] - p[i];
    const double len = 0.5 * (a.norm() + b.norm());
    if (!(len > 1.0)) continue;
    a -= a.dot(n) * n;
    b -= b.dot(n) * n;
    const double turn = std::atan2(a.cross(b).dot(n), a.dot(b));
    worst = std::max(worst, std::abs(turn) / len);
  }
  return worst;
}

struct Actuators {
  double limit_N_m = 0.0;
  std::optional<ReactionWheelArray> wheels;
  Eigen::Vector3d dead_band_N_m = Eigen::Vector3d::Zero();  ///< per body axis
  Eigen::MatrixXd pinv;                                     ///< wheels: W^T (W W^T)^-1
};

Actuators actuatorsOf(const SpacecraftSpec& sc) {
  Actuators a;
  if (sc.wheels) {
    ReactionWheelConfig c;
    for (const Vec3d& x : sc.wheels->axes_body) c.axes_body.push_back(toEigen(x));
    if (c.axes_body.empty()) c.axes_body = orthogonalWheelAxes();
    c.max_torque_N_m = sc.wheels->max_torque_N_m;
    c.max_momentum_N_m_s = sc.wheels->max_momentum_N_m_s;
    a.wheels.emplace(c);
    a.limit_N_m = c.max_torque_N_m;
    const Eigen::MatrixXd w = a.wheels->axes();
    a.pinv = w.transpose() * (w * w.transpose()).inverse();
    a.dead_band_N_m = sc.min_torque_N_m * w.cwiseAbs().rowwise().sum();
  } else {
    a.limit_N_m = sc.max_torque_N_m;
    a.dead_band_N_m.setConstant(sc.min_torque_N_m);
  }
  return a;
}

// Peak actuator torque (per axis or per wheel) needed to produce body torque m.
double actuatorPeak(const Actuators& a, const Eigen::Vector3d& m) {
  if (a.wheels) return (a.pinv * m).cwiseAbs().maxCoeff();
  return m.cwiseAbs().maxCoeff();
}

}  // namespace

RouteAnalysis analyseRoute(const Mission& mission, const GuidancePlan& plan, const RouteGuidance& route) {
  RouteAnalysis out;
  const Eigen::Matrix3d J = toEigen(mission.spacecraft.inertia_kg_m2);
  const Eigen::Matrix3d dJ = toEigen(mission.disturbances.inertia_error_kg_m2);
  const Eigen::Matrix3d Jc = J - dJ;
  validateInertia(J, "spacecraft.inertia_kg_m2");
  validateInertia(Jc, "spacecraft.inertia_kg_m2 - disturbances.inertia_error_kg_m2");
  out.gains = controllerGains(mission.controller, Jc);
  const Actuators act = actuatorsOf(mission.spacecraft);
  out.torque_limit_N_m = act.limit_N_m;
  const DisturbanceModel dist = DisturbanceModel::fromSpec(mission.spacecraft, mission.disturbances);
  const bool gg_estimate = mission.disturbances.gravity_gradient;
  const Eigen::Quaterniond q_cam_from_body = cameraFromBody(mission.camera);
  const OrbitEnvironmentFn environment = planEnvironment(plan);
  const double period = mission.controller.period_s;

  const long n = std::max(2L, static_cast<long>(std::ceil((route.t1_s - route.t0_s) / period)));
  Eigen::Vector3d m_max = Eigen::Vector3d::Zero();
  Eigen::Vector3d m_req_prev = Eigen::Vector3d::Zero();
  double max_hold_rate = 0.0;  // |dM_req/dt|, N m/s
  for (long k = 0; k <= n; ++k) {
    const double t = std::min(route.t0_s + k * period, route.t1_s);
    const ReferenceAttitude ref = routeReferenceAt(plan, route, q_cam_from_body, t);
    const OrbitEnvironment env = environment(t);
    const Eigen::Matrix3d R = ref.q_body_from_eci.toRotationMatrix();
    const Eigen::Vector3d& w = ref.w_body_eci_rad_s;
    const Eigen::Vector3d& eps = ref.eps_body_eci_rad_s2;
    Eigen::Vector3d m = dist.evaluate(R, dist.prepare(env)).total_N_m();
    if (gg_estimate) m -= gravity_gradient_torque_N_m(Jc, R * env.r_eci_m);
    m -= dJ * eps + w.cross(dJ * w);
    m_max = m_max.cwiseMax(m.cwiseAbs());
    const Eigen::Vector3d m_req = Jc * eps + w.cross(Jc * w);
    if (k > 0) max_hold_rate = std::max(max_hold_rate, (m_req - m_req_prev).norm() / period);
    m_req_prev = m_req;
    const double peak = actuatorPeak(act, m_req);
    if (peak / act.limit_N_m > out.peak_torque_ratio) {
      out.peak_torque_ratio = peak / act.limit_N_m;
      out.peak_torque_t_s = t;
      out.peak_required_torque_N_m = peak;
    }
    if (w.norm() > out.max_reference_rate_rad_s) {
      out.max_reference_rate_rad_s = w.norm();
      out.max_reference_rate_t_s = t;
    }
  }
  out.max_unmodelled_torque_N_m =
      m_max + act.dead_band_N_m + Eigen::Vector3d::Constant(max_hold_rate * period);
  out.bounds = errorBounds(J, out.gains, out.max_unmodelled_torque_N_m);

  // Ground trace every second (and at the end) for the curvature and the largest range.
  std::vector<Eigen::Vector3d> trace;
  const Ellipsoid& earth = plan.environment().ellipsoid();
  for (double t = route.t0_s;; t = std::min(t + 1.0, route.t1_s)) {
    const GuidanceSample g = plan.sample(route, t);
    out.max_range_m = std::max(out.max_range_m, g.range_m);
    trace.push_back(earth.toEcef_m(g.target));
    if (t >= route.t1_s) break;
  }
  out.max_curvature_1_m = maxTraceCurvature_1_m(earth, trace);

  const Camera& cam = plan.environment().camera();
  out.pointing_error_estimate_m = pointingErrorEstimate_m(out.max_range_m, out.bounds.attitudeNorm_rad());
  out.imv_error_estimate = imvErrorEstimate(cam.focal_length_m, out.bounds.attitudeNorm_rad(),
                                              out.bounds.rateNorm_rad_s(), out.max_reference_rate_rad_s,
                                              cam.image_speed_m_s);
  out.max_rate_estimate_rad_s = maxRateEstimate_rad_s(act.limit_N_m, J);
  out.curvature_limit_1_m =
      curvatureLimit_1_m(cam.focal_length_m, out.max_rate_estimate_rad_s, out.max_range_m, cam.image_speed_m_s);
  return out;
}

std::string actuatorShortfall(const RouteAnalysis& a, std::optional<double> max_rate_deg_s) {
  std::ostringstream msg;
  if (a.peak_torque_ratio > 1.0) {
    msg << "at t = " << a.peak_torque_t_s << " s the guidance needs " << a.peak_required_torque_N_m
        << " N m from one actuator, beyond its limit of " << a.torque_limit_N_m
        << " N m: the actuators can never follow this route";
  } else if (max_rate_deg_s && a.max_reference_rate_rad_s * kRadToDeg > *max_rate_deg_s) {
    msg << "at t = " << a.max_reference_rate_t_s << " s the guidance turns at "
        << a.max_reference_rate_rad_s * kRadToDeg << " deg/s, beyond spacecraft.max_rate_deg_s = "
        << *max_rate_deg_s << ": the spacecraft cannot follow this route";
  }
  return msg.str();
}

void checkActuatorsCanFollow(const RouteAnalysis& a, const RouteGuidance& route,
                             std::optional<double> max_rate_deg_s) {
  const std::string why = actuatorShortfall(a, max_rate_deg_s);
  if (why.empty()) return;
  throw NoSolutionError("/routes/" + std::to_string(route.route_index) +
                        (route.name.empty() ? "" : " ('" + route.name + "')") + ": " + why);
}

}  // namespace vizir
