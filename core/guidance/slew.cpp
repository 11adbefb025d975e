#include "core/guidance/slew.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/earth/constants.hpp"
#include "core/frames/eci_ecef.hpp"
#include "core/math/hermite.hpp"
#include "core/math/mrp.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

constexpr int kChecks = 400;

}  // namespace

SlewLimits SlewLimits::fromMission(const Mission& m) {
  SlewLimits l;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) l.inertia_kg_m2(i, j) = m.spacecraft.inertia_kg_m2[i][j];
  const auto& q = m.camera.mount_quat_cam_from_body;
  l.R_body_from_cam = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix().transpose();
  l.max_torque_N_m = m.spacecraft.max_torque_N_m;
  if (m.spacecraft.max_rate_deg_s) l.max_rate_rad_s = *m.spacecraft.max_rate_deg_s * kDegToRad;
  return l;
}

bool SlewPeaks::within(const SlewLimits& l) const {
  return max_torque_N_m <= l.max_torque_N_m && (!l.max_rate_rad_s || max_rate_rad_s <= *l.max_rate_rad_s);
}

AttitudeSample camEciFromCamEcef(const GuidanceEnvironment& env, double t, const AttitudeSample& a) {
  const Eigen::Matrix3d R_ecef_from_eci = env.earthRotation().R_ecef_from_eci(t);
  const Eigen::Vector3d earth_cam = a.q.toRotationMatrix() * earthAngularVelocityEcef_rad_s();
  AttitudeSample out;
  out.q = (a.q * Eigen::Quaterniond(R_ecef_from_eci)).normalized();
  out.w_rad_s = a.w_rad_s + earth_cam;
  out.eps_rad_s2 = a.eps_rad_s2 - a.w_rad_s.cross(earth_cam);
  return out;
}

AttitudeSample camEcefFromCamEci(const GuidanceEnvironment& env, double t, const AttitudeSample& a) {
  const Eigen::Matrix3d R_ecef_from_eci = env.earthRotation().R_ecef_from_eci(t);
  AttitudeSample out;
  out.q = (a.q * Eigen::Quaterniond(R_ecef_from_eci).conjugate()).normalized();
  const Eigen::Vector3d earth_cam = out.q.toRotationMatrix() * earthAngularVelocityEcef_rad_s();
  out.w_rad_s = a.w_rad_s - earth_cam;
  out.eps_rad_s2 = a.eps_rad_s2 + out.w_rad_s.cross(earth_cam);
  return out;
}

Slew::Slew(const GuidanceEnvironment& env, const SlewEnd& from, const SlewEnd& to)
    : env_(env), from_(from), to_(to), T_(to.t_s - from.t_s) {
  if (!(T_ > 0.0)) throw InputError("a slew needs a positive duration");
  const AttitudeSample a = camEciFromCamEcef(env, from.t_s, from.cam_ecef);
  const AttitudeSample b = camEciFromCamEcef(env, to.t_s, to.cam_ecef);
  lambda_a_ = a.q.conjugate();
  Eigen::Quaterniond delta = lambda_a_.conjugate() * b.q.conjugate();
  if (delta.w() < 0.0) delta.coeffs() *= -1.0;
  const Eigen::Vector3d s0 = Eigen::Vector3d::Zero(), s1 = mrpFromQuaternion(delta);
  const Eigen::Vector3d sd0 = mrpRate(s0, a.w_rad_s), sd1 = mrpRate(s1, b.w_rad_s);
  // Quintic in x = t / T from value, first, second derivative (in t) at both ends.
  c_ = quinticHermiteCoefficients<Eigen::Vector3d>(
      s0, T_ * sd0, T_ * T_ * mrpSecondDerivative(s0, sd0, a.w_rad_s, a.eps_rad_s2), s1, T_ * sd1,
      T_ * T_ * mrpSecondDerivative(s1, sd1, b.w_rad_s, b.eps_rad_s2));
}

AttitudeSample Slew::inertialAt(double t_s) const {
  const double x = std::clamp((t_s - from_.t_s) / T_, 0.0, 1.0);
  const Eigen::Vector3d s = quinticDerivativeInU(c_, x, 0);
  Eigen::Vector3d sd = quinticDerivativeInU(c_, x, 1), sdd = quinticDerivativeInU(c_, x, 2);
  sd /= T_;
  sdd /= T_ * T_;
  AttitudeSample out;
  out.q = (lambda_a_ * quaternionFromMrp(s)).conjugate();
  out.w_rad_s = angularVelocityFromMrp(s, sd);
  out.eps_rad_s2 = angularAccelerationFromMrp(s, sd, sdd);
  return out;
}

SlewPeaks Slew::peaks(const SlewLimits& l) const {
  SlewPeaks p;
  for (int i = 0; i <= kChecks; ++i) {
    const AttitudeSample a = inertialAt(from_.t_s + T_ * i / kChecks);
    const Eigen::Vector3d w = l.R_body_from_cam * a.w_rad_s, e = l.R_body_from_cam * a.eps_rad_s2;
    p.max_rate_rad_s = std::max(p.max_rate_rad_s, w.norm());
    p.max_torque_N_m =
        std::max(p.max_torque_N_m, (l.inertia_kg_m2 * e + w.cross(l.inertia_kg_m2 * w)).norm());
  }
  return p;
}

AttitudeTrack Slew::track(double node_step_s) const {
  const int n = std::max(2, static_cast<int>(std::ceil(T_ / node_step_s)));
  std::vector<AttitudeNode> nodes;
  for (int k = 0; k <= n; ++k) {
    AttitudeNode node;
    node.t_s = k == n ? to_.t_s : from_.t_s + T_ * k / n;
    const AttitudeSample a = k == 0   ? from_.cam_ecef
                             : k == n ? to_.cam_ecef
                                      : camEcefFromCamEci(env_, node.t_s, inertialAt(node.t_s));
    node.q = a.q;
    node.w_rad_s = a.w_rad_s;
    node.eps_rad_s2 = a.eps_rad_s2;
    nodes.push_back(node);
  }
  return AttitudeTrack(nodes);
}

double minimumSlewDuration_s(const GuidanceEnvironment& env, const SlewEnd& from,
                             const SlewEnd& to, const SlewLimits& limits) {
  auto ok = [&](double T) {
    SlewEnd b = to;
    b.t_s = from.t_s + T;
    return Slew(env, from, b).peaks(limits).within(limits);
  };
  double hi = std::max(1.0, to.t_s - from.t_s), lo = 0.0;
  while (!ok(hi)) {
    lo = hi;
    hi *= 1.5;
    if (hi > kSecondsPerDay) throw NoSolutionError("no slew within the spacecraft's limits joins these routes");
  }
  while (hi - lo > 1e-3 * hi) {
    const double mid = 0.5 * (lo + hi);
    (ok(mid) ? hi : lo) = mid;
  }
  return hi;
}

Slew planSlew(const GuidanceEnvironment& env, const SlewEnd& from, const SlewEnd& to,
              const SlewLimits& limits) {
  Slew slew(env, from, to);
  const SlewPeaks p = slew.peaks(limits);
  if (p.within(limits)) return slew;
  const double need = minimumSlewDuration_s(env, from, to, limits);
  std::ostringstream msg;
  msg << "the slew from t = " << from.t_s << " s to t = " << to.t_s << " s needs "
      << p.max_torque_N_m << " N m (limit " << limits.max_torque_N_m << ") and "
      << p.max_rate_rad_s * kRadToDeg << " deg/s";
  if (limits.max_rate_rad_s) msg << " (limit " << *limits.max_rate_rad_s * kRadToDeg << ")";
  msg << "; it needs about " << need << " s, " << need - slew.duration_s()
      << " s more than the gap of " << slew.duration_s() << " s";
  throw InputError(msg.str());
}

}  // namespace vizir
