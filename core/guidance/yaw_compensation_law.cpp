#include "core/guidance/yaw_compensation_law.hpp"

#include <stdexcept>

#include "core/guidance/centre_yaw.hpp"

namespace vizir {

CentreYawCompensation::CentreYawCompensation(std::shared_ptr<const AttitudeLaw> pointing,
                                             const GuidanceEnvironment& env)
    : pointing_(std::move(pointing)), env_(env) {
  if (!pointing_) throw std::invalid_argument("CentreYawCompensation needs a base law");
}

Eigen::Quaterniond CentreYawCompensation::q_cam_from_ecef(double t_s) const {
  const SpacecraftSample s = env_.at(t_s);
  const Eigen::Matrix3d R = pointing_->R_ecef_from_cam(t_s);
  const Eigen::Vector3d n = R.col(2), a = R.col(0);
  const std::optional<GroundTarget> aim = pointing_->target(t_s);
  if (!aim) throw std::logic_error("CentreYawCompensation: the base law aims at no ground point");
  const double range_m = aim->range_m.value_or((aim->point_ecef_m - s.ecef.r_m).norm());
  const double h = 0.01;
  const Eigen::Vector3d n_dot =
      (pointing_->R_ecef_from_cam(t_s + h).col(2) - pointing_->R_ecef_from_cam(t_s - h).col(2)) / (2 * h);
  const Eigen::Vector3d x = centreYawAxis(n, a, s.ecef.v_m_s, range_m, n.cross(n_dot));
  Eigen::Matrix3d R_ecef_from_cam;
  R_ecef_from_cam << x, n.cross(x), n;
  return Eigen::Quaterniond(R_ecef_from_cam.transpose()).normalized();
}

}  // namespace vizir
