#include "core/guidance/zero_pitch_law.hpp"

#include <sstream>

#include "core/earth/ray_ellipsoid.hpp"
#include "core/frames/eci_ecef.hpp"
#include "core/guidance/centre_yaw.hpp"
#include "core/guidance/program_angles.hpp"
#include "core/util/errors.hpp"

namespace vizir {

ZeroPitchLaw::ZeroPitchLaw(const GuidanceEnvironment& env, double roll_rad, double t0_s,
                           double t1_s)
    : env_(env), roll_rad_(roll_rad), t0_s_(t0_s), t1_s_(t1_s) {}

Eigen::Quaterniond ZeroPitchLaw::q_cam_from_ecef(double t_s) const {
  const SpacecraftSample s = env_.at(t_s);
  const Eigen::Matrix3d R_ecef_from_orb = s.R_ecef_from_eci * s.R_orbital_from_eci.transpose();
  const Eigen::Matrix3d R_orb_from_cam0 = R_orbital_from_cam({0.0, roll_rad_, 0.0});
  const Eigen::Vector3d n = R_ecef_from_orb * R_orb_from_cam0.col(2);
  const Eigen::Vector3d a = R_ecef_from_orb * R_orb_from_cam0.col(0);
  const RayIntersection hit = intersectRay(env_.ellipsoid(), s.ecef.r_m, n);
  if (hit.hit != RayHit::Hit) {
    std::ostringstream msg;
    msg << "at t = " << t_s << " s the line of sight at roll " << roll_rad_ * 57.29577951308232
        << " deg misses the Earth";
    throw NoSolutionError(msg.str());
  }
  // The law's rate relative to the Earth, less its (free) boresight component: the orbital
  // frame's rotation minus the Earth's, in ECEF axes.
  const Eigen::Vector3d w_perp =
      s.R_ecef_from_eci * s.w_orbital_eci_rad_s - earthAngularVelocityEcef_rad_s();
  const Eigen::Vector3d x = centreYawAxis(n, a, s.ecef.v_m_s, hit.range_m, w_perp);
  Eigen::Matrix3d R_ecef_from_cam;
  R_ecef_from_cam << x, n.cross(x), n;
  return Eigen::Quaterniond(R_ecef_from_cam.transpose()).normalized();
}

}  // namespace vizir
