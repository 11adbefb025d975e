#include "core/guidance/route_following_law.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/earth/constants.hpp"
#include "core/earth/ellipsoid_normal.hpp"
#include "core/imaging/visibility_rule.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

struct RouteFrame {
  Eigen::Vector3d e1, e2, e3;
  double rho_m;
  double tau_along_e2;
};

RouteFrame routeFrame(const Eigen::Vector3d& r_sat, const Eigen::Vector3d& r_p,
                      const Eigen::Vector3d& tau) {
  RouteFrame f;
  const Eigen::Vector3d rho = r_p - r_sat;
  f.rho_m = rho.norm();
  f.e1 = rho / f.rho_m;
  const Eigen::Vector3d tau_perp = tau - tau.dot(f.e1) * f.e1;
  f.tau_along_e2 = tau_perp.norm();
  f.e2 = tau_perp / f.tau_along_e2;
  f.e3 = f.e1.cross(f.e2);
  return f;
}

[[noreturn]] void refuse(double t_s, const std::string& why) {
  std::ostringstream msg;
  msg << "at t = " << t_s << " s " << why;
  throw NoSolutionError(msg.str());
}

}  // namespace

RouteFollowingLaw::RouteFollowingLaw(const GuidanceEnvironment& env, const RouteCurve& curve,
                                     double t0_s, double max_duration_s, double max_off_nadir_rad,
                                     double step_s)
    : env_(env), curve_(curve), max_off_nadir_rad_(max_off_nadir_rad), step_s_(step_s) {
  const int n_before = static_cast<int>(std::ceil(4 * kStencilStep_s / step_s));
  t_first_ = t0_s - n_before * step_s;
  s_nodes_.assign(n_before + 1, 0.0);
  for (int k = n_before - 1; k >= 0; --k)
    s_nodes_[k] = rk4Step(t_first_ + (k + 1) * step_s, s_nodes_[k + 1], -step_s);
  const double length = curve.length_m();
  const double margin = 4 * kStencilStep_s + step_s;
  double t = t0_s;
  t_end_ = t0_s + max_duration_s;
  bool reached = false;
  while (true) {
    const double s = s_nodes_.back();
    if (!reached && s >= length) {
      // Bisection on the dense output for the time the route's end is imaged.
      double lo = t - step_s, hi = t;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (arcLengthAt(mid) < length ? lo : hi) = mid;
      }
      t_end_ = std::min(t_end_, 0.5 * (lo + hi));
      reached = true;
    }
    if (t >= t_end_ + margin) break;
    s_nodes_.push_back(rk4Step(t, s, step_s));
    t += step_s;
  }
  s_dot_nodes_.resize(s_nodes_.size());
  for (size_t k = 0; k < s_nodes_.size(); ++k)
    s_dot_nodes_[k] = sRate(t_first_ + k * step_s, s_nodes_[k]);
}

double RouteFollowingLaw::sRate(double t_s, double s_m) const {
  const SpacecraftSample sc = env_.at(t_s);
  const Eigen::Vector3d r_p = curve_.point_ecef_m(s_m);
  const RouteFrame f = routeFrame(sc.ecef.r_m, r_p, curve_.tangent_ecef(s_m));
  const double off_nadir = offNadirAngle_rad(f.e1, sc.ecef.r_m);
  if (off_nadir > max_off_nadir_rad_) {
    std::ostringstream why;
    why << "the route point is " << off_nadir * kRadToDeg << " deg off nadir, beyond the limit of "
        << max_off_nadir_rad_ * kRadToDeg << " deg";
    refuse(t_s, why.str());
  }
  // Visible only if the sight line enters the surface there: rho . n < 0 (n the outward normal).
  const Geodetic g = env_.ellipsoid().toGeodetic(r_p);
  if (!sightEntersSurface(f.e1, ellipsoidNormalEcef(g.lat_rad, g.lon_rad))) refuse(t_s, "the route point is behind the Earth's limb");
  if (f.tau_along_e2 < 1e-3) refuse(t_s, "the route runs along the line of sight");
  return env_.camera().image_speed_m_s * f.rho_m /
         (env_.camera().focal_length_m * f.tau_along_e2);
}

double RouteFollowingLaw::rk4Step(double t, double s, double h) const {
  const double k1 = sRate(t, s);
  const double k2 = sRate(t + h / 2, s + h / 2 * k1);
  const double k3 = sRate(t + h / 2, s + h / 2 * k2);
  const double k4 = sRate(t + h, s + h * k3);
  return s + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}

double RouteFollowingLaw::arcLengthAt(double t_s) const {
  const double u = (t_s - t_first_) / step_s_;
  const long k = std::clamp<long>(static_cast<long>(std::floor(u)), 0, s_nodes_.size() - 2);
  const double tk = t_first_ + k * step_s_;
  // While the nodes are being built (the end-time search) there is no rate table yet.
  if (s_dot_nodes_.size() != s_nodes_.size())
    return t_s == tk ? s_nodes_[k] : rk4Step(tk, s_nodes_[k], t_s - tk);
  const double x = (t_s - tk) / step_s_, h = step_s_;
  const double x2 = x * x, x3 = x2 * x;
  return (2 * x3 - 3 * x2 + 1) * s_nodes_[k] + (x3 - 2 * x2 + x) * h * s_dot_nodes_[k] +
         (-2 * x3 + 3 * x2) * s_nodes_[k + 1] + (x3 - x2) * h * s_dot_nodes_[k + 1];
}

std::optional<GroundTarget> RouteFollowingLaw::target(double t_s) const {
  GroundTarget g;
  g.arc_length_m = arcLengthAt(t_s);
  g.point_ecef_m = curve_.point_ecef_m(*g.arc_length_m);
  return g;
}

Eigen::Quaterniond RouteFollowingLaw::q_cam_from_ecef(double t_s) const {
  const SpacecraftSample sc = env_.at(t_s);
  const double s = arcLengthAt(t_s);
  const RouteFrame f = routeFrame(sc.ecef.r_m, curve_.point_ecef_m(s), curve_.tangent_ecef(s));
  Eigen::Matrix3d R_ecef_from_cam;
  R_ecef_from_cam << f.e2, f.e3, f.e1;
  return Eigen::Quaterniond(R_ecef_from_cam.transpose()).normalized();
}

}  // namespace vizir
