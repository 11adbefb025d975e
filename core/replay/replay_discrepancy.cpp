#include "core/replay/replay_discrepancy.hpp"

#include <algorithm>
#include <cmath>

namespace vizir {

const RouteGuidance* planStretchAt(const GuidancePlan& plan, double t_s) {
  for (const RouteGuidance& r : plan.routes())
    if (t_s >= r.t0_s && t_s <= r.t1_s) return &r;
  return nullptr;
}

Discrepancy discrepancyAgainst(const ReplaySample& tm, const GuidanceSample& g,
                               const Eigen::Quaterniond& q_cam_from_body) {
  Discrepancy d;
  d.t_s = tm.t_s;
  if (tm.has_attitude) {
    const Eigen::Matrix3d R_body_from_cam = q_cam_from_body.conjugate().toRotationMatrix();
    const Eigen::Quaterniond q_plan = (q_cam_from_body.conjugate() * g.q_cam_from_eci).normalized();
    Eigen::Quaterniond q_err = (tm.attitude.q_body_from_eci * q_plan.conjugate()).normalized();
    if (q_err.w() < 0) q_err.coeffs() = -q_err.coeffs();
    const Eigen::AngleAxisd aa(q_err);
    d.has_attitude = true;
    d.attitude_angle_rad = aa.angle();
    d.attitude_error_body_rad = aa.angle() * aa.axis();
    const Eigen::Vector3d w_plan_body = R_body_from_cam * g.w_cam_eci_rad_s;
    d.rate_difference_rad_s = (tm.attitude.w_body_eci_rad_s - q_err * w_plan_body).norm();
  }
  if (tm.has_position) {
    d.has_position = true;
    d.position_difference_m = (tm.eci.r_m - g.eci.r_m).norm();
  }
  return d;
}

Discrepancy discrepancyAt(const ReplaySample& tm, const GuidancePlan& plan,
                          const Eigen::Quaterniond& q_cam_from_body) {
  const RouteGuidance* stretch = planStretchAt(plan, tm.t_s);
  if (!stretch) {
    Discrepancy d;
    d.t_s = tm.t_s;
    return d;
  }
  return discrepancyAgainst(tm, plan.sample(*stretch, tm.t_s), q_cam_from_body);
}

std::vector<Discrepancy> discrepancySeries(const TelemetryReplay& replay, const GuidancePlan& plan,
                                           const Eigen::Quaterniond& q_cam_from_body, double step_s,
                                           size_t max_samples) {
  const double span = replay.t1_s() - replay.t0_s();
  const double step = std::max(step_s, span / static_cast<double>(std::max<size_t>(max_samples, 2) - 1));
  const size_t n = static_cast<size_t>(std::floor(span / step)) + 1;
  std::vector<Discrepancy> out;
  out.reserve(n);
  for (size_t i = 0; i < n; ++i)
    out.push_back(discrepancyAt(replay.at(replay.t0_s() + step * static_cast<double>(i)), plan, q_cam_from_body));
  return out;
}

}  // namespace vizir
