#include "core/guidance/optimal/optimal_path_law.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/guidance/optimal/edge_optimum.hpp"
#include "core/math/finite_difference.hpp"
#include "core/math/angles.hpp"
#include "core/math/minimize_1d.hpp"
#include "core/math/quaternion_kinematics.hpp"

namespace vizir {
namespace {

Eigen::Quaterniond yawed(double delta, const Eigen::Quaterniond& q) {
  return (Eigen::Quaterniond(Eigen::AngleAxisd(-delta, Eigen::Vector3d::UnitZ())) * q).normalized();
}

// Natural cubic spline second derivatives on a uniform grid (tridiagonal, Thomas algorithm).
std::vector<double> splineMoments(const std::vector<double>& y, double h) {
  const size_t n = y.size();
  std::vector<double> m(n, 0.0);
  if (n < 3) return m;
  std::vector<double> c(n, 0.0), d(n, 0.0);
  for (size_t i = 1; i + 1 < n; ++i) {
    const double rhs = 6.0 * (y[i + 1] - 2.0 * y[i] + y[i - 1]) / (h * h);
    const double denom = 4.0 - c[i - 1];
    c[i] = 1.0 / denom;
    d[i] = (rhs - d[i - 1]) / denom;
  }
  for (size_t i = n - 2; i >= 1; --i) m[i] = d[i] - c[i] * m[i + 1];
  return m;
}

}  // namespace

OptimalPathLaw::OptimalPathLaw(std::shared_ptr<const AttitudeLaw> pointing,
                               const GuidanceEnvironment& env, int reference_array,
                               double height_m, double step_s)
    : pointing_(std::move(pointing)) {
  node_t0_ = validFrom_s();
  node_step_ = step_s;
  const int n = static_cast<int>(std::floor((validTo_s() - node_t0_) / node_step_)) + 1;
  double prev = 0.0;
  for (int k = 0; k < n; ++k) {
    const double t = node_t0_ + k * node_step_;
    const SpacecraftSample s = env.at(t);
    const EdgeProblem p{&env.ellipsoid(), &env.camera(), s.ecef.r_m, s.ecef.v_m_s,
                        reference_array, height_m};
    // The route frame and its rate (relative to ECEF, camera axes) from a 4th-order stencil.
    const double h = 0.01;
    const Eigen::Quaterniond q0 = pointing_->q_cam_from_ecef(t);
    const Eigen::Vector4d w0 = toWxyz(q0);
    auto at = [&](double dt) {
      Eigen::Vector4d q = toWxyz(pointing_->q_cam_from_ecef(t + dt));
      return q.dot(w0) < 0 ? Eigen::Vector4d(-q) : q;
    };
    const Eigen::Vector4d dq = centralFirstDerivative(at(-2 * h), at(-h), at(h), at(2 * h), h);
    const Eigen::Vector3d w_route = angularVelocityFromQuatRate(w0, dq);
    auto J = [&](double delta) {
      const Eigen::Quaterniond q = yawed(delta, q0);
      const Eigen::Matrix3d Rz = Eigen::AngleAxisd(-delta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      const auto fit = edgeResiduals(p, q.toRotationMatrix(), Rz * w_route);
      return fit ? fit->J : std::numeric_limits<double>::infinity();
    };
    if (k == 0) {
      double best = 0.0, best_j = J(0.0);
      for (double d = -45.0; d <= 45.0; d += 1.0)
        if (const double j = J(d * kDegToRad); j < best_j) best = d * kDegToRad, best_j = j;
      prev = best;
    }
    prev = localMinimum(J, prev, 0.2 * kDegToRad, 10 * kDegToRad, 1e-10).x;
    yaw_.push_back(prev);
  }
  m_ = splineMoments(yaw_, node_step_);
}

double OptimalPathLaw::yawAt(double t_s) const {
  if (yaw_.size() == 1) return yaw_[0];
  const double u = (t_s - node_t0_) / node_step_;
  const long k = std::clamp<long>(static_cast<long>(std::floor(u)), 0, yaw_.size() - 2);
  const double h = node_step_, a = (node_t0_ + (k + 1) * h - t_s) / h, b = 1.0 - a;
  return a * yaw_[k] + b * yaw_[k + 1] +
         ((a * a * a - a) * m_[k] + (b * b * b - b) * m_[k + 1]) * h * h / 6.0;
}

Eigen::Quaterniond OptimalPathLaw::q_cam_from_ecef(double t_s) const {
  return yawed(yawAt(t_s), pointing_->q_cam_from_ecef(t_s));
}

PathLaw makePathLaw(const GuidanceEnvironment& env, const RouteCurve& curve, double t0_s,
                    double max_duration_s, double max_off_nadir_rad, LawKind kind,
                    int reference_array, double height_m) {
  PathLaw out;
  out.pointing = std::make_shared<RouteFollowingLaw>(env, curve, t0_s, max_duration_s, max_off_nadir_rad);
  out.law = kind == LawKind::Optimal
                ? std::make_shared<OptimalPathLaw>(out.pointing, env, reference_array, height_m)
                : std::static_pointer_cast<const AttitudeLaw>(out.pointing);
  return out;
}

}  // namespace vizir
