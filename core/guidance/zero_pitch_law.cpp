#include "core/guidance/zero_pitch_law.hpp"

#include <sstream>

#include "core/earth/constants.hpp"
#include "core/earth/ray_ellipsoid.hpp"
#include "core/guidance/centre_yaw.hpp"
#include "core/guidance/local_orbital_frame.hpp"
#include "core/guidance/program_angles.hpp"
#include "core/util/errors.hpp"

namespace vizir {

ZeroPitchLaw::ZeroPitchLaw(const GuidanceEnvironment& env, double roll_rad, double t0_s,
                           double t1_s, VerticalKind vertical)
    : env_(env), roll_rad_(roll_rad), t0_s_(t0_s), t1_s_(t1_s), vertical_(vertical) {}

std::pair<Eigen::Vector3d, Eigen::Vector3d> ZeroPitchLaw::axesAt(const SpacecraftSample& s) const {
  const Eigen::Matrix3d R = R_ecef_from_orbital(s, vertical_, env_.ellipsoid()) *
                            R_orbital_from_cam({0.0, roll_rad_, 0.0});
  return {R.col(2), R.col(0)};
}

Eigen::Quaterniond ZeroPitchLaw::q_cam_from_ecef(double t_s) const {
  const SpacecraftSample s = env_.at(t_s);
  const auto [n, a] = axesAt(s);
  const RayIntersection hit = intersectRay(env_.ellipsoid(), s.ecef.r_m, n);
  if (hit.hit != RayHit::Hit) {
    std::ostringstream msg;
    msg << "at t = " << t_s << " s the line of sight at roll " << roll_rad_ * kRadToDeg
        << " deg misses the Earth";
    throw NoSolutionError(msg.str());
  }
  const double h = 0.01;
  const Eigen::Vector3d n_dot = (axesAt(env_.at(t_s + h)).first - axesAt(env_.at(t_s - h)).first) / (2 * h);
  const Eigen::Vector3d x = centreYawAxis(n, a, s.ecef.v_m_s, hit.range_m, n.cross(n_dot));
  Eigen::Matrix3d R_ecef_from_cam;
  R_ecef_from_cam << x, n.cross(x), n;
  return Eigen::Quaterniond(R_ecef_from_cam.transpose()).normalized();
}

}  // namespace vizir
