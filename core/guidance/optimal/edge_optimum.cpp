#include "core/guidance/optimal/edge_optimum.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "core/imaging/sight.hpp"
#include "core/math/minimize_1d.hpp"

namespace vizir {
namespace {

struct EdgeModel {
  ImageVelocityLinear left, right;
};

std::optional<EdgeModel> edgeModel(const EdgeProblem& p, const Eigen::Matrix3d& R) {
  const Camera& cam = *p.camera;
  const DetectorArray& arr = cam.arrays.at(p.reference_array);
  const CameraPose pose{p.r_ecef_m, p.v_ecef_m_s, R};
  const auto l = sightAt(*p.earth, pose, arr.left(), cam.focal_length_m, p.height_m);
  const auto r = sightAt(*p.earth, pose, arr.right(), cam.focal_length_m, p.height_m);
  if (!l || !r) return std::nullopt;
  return EdgeModel{imvLinear(pose, *l, cam.focal_length_m), imvLinear(pose, *r, cam.focal_length_m)};
}

EdgeFit fitAt(const EdgeModel& m, double vstar, const Eigen::Vector3d& w) {
  EdgeFit fit;
  fit.w_cam_ecef_rad_s = w;
  const ImageVelocity l = m.left.at(w), r = m.right.at(w);
  fit.res_left = {l.vx_m_s - vstar, l.vz_m_s};
  fit.res_right = {r.vx_m_s - vstar, r.vz_m_s};
  fit.J = fit.res_left.vx_m_s * fit.res_left.vx_m_s + fit.res_right.vx_m_s * fit.res_right.vx_m_s +
          fit.res_left.vz_m_s * fit.res_left.vz_m_s + fit.res_right.vz_m_s * fit.res_right.vz_m_s;
  return fit;
}

}  // namespace

std::optional<EdgeFit> edgeResiduals(const EdgeProblem& p, const Eigen::Matrix3d& R,
                                     const Eigen::Vector3d& w) {
  const auto m = edgeModel(p, R);
  if (!m) return std::nullopt;
  return fitAt(*m, p.camera->image_speed_m_s, w);
}

std::optional<EdgeFit> edgeOptimalRate(const EdgeProblem& p, const Eigen::Matrix3d& R) {
  const auto m = edgeModel(p, R);
  if (!m) return std::nullopt;
  const double vstar = p.camera->image_speed_m_s;
  Eigen::Matrix<double, 4, 3> a;
  a.row(0) = m->left.dvx_dw_m.transpose();
  a.row(1) = m->right.dvx_dw_m.transpose();
  a.row(2) = m->left.dvz_dw_m.transpose();
  a.row(3) = m->right.dvz_dw_m.transpose();
  const Eigen::Vector4d b(vstar - m->left.at_zero_rate.vx_m_s, vstar - m->right.at_zero_rate.vx_m_s,
                          -m->left.at_zero_rate.vz_m_s, -m->right.at_zero_rate.vz_m_s);
  const Eigen::Vector3d w = (a.transpose() * a).ldlt().solve(a.transpose() * b);
  return fitAt(*m, vstar, w);
}

std::optional<YawOptimum> optimalYawNear(const EdgeProblem& p,
                                         const std::function<Eigen::Matrix3d(double)>& attitude,
                                         double yaw_guess, double max_span) {
  auto J = [&](double yaw) {
    const auto fit = edgeOptimalRate(p, attitude(yaw));
    return fit ? fit->J : std::numeric_limits<double>::infinity();
  };
  const Minimum1d m = localMinimum(J, yaw_guess, 0.5 * 3.141592653589793 / 180.0, max_span, 1e-9);
  const auto fit = edgeOptimalRate(p, attitude(m.x));
  if (!fit) return std::nullopt;
  return YawOptimum{m.x, *fit};
}

}  // namespace vizir
