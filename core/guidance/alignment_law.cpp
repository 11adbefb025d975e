#include "core/guidance/alignment_law.hpp"

#include <Eigen/LU>
#include <cmath>
#include <sstream>

#include "core/frames/eci_ecef.hpp"
#include "core/guidance/centre_yaw.hpp"
#include "core/guidance/local_orbital_frame.hpp"
#include "core/imaging/sight.hpp"
#include "core/math/angles.hpp"
#include "core/math/quaternion_kinematics.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

GroundSight sightOrThrow(const GuidanceEnvironment& env, const CameraPose& pose,
                         const FocalPoint& fp, double t_s) {
  const auto s = sightAt(env.ellipsoid(), pose, fp, env.camera().focal_length_m, 0.0);
  if (!s) {
    std::ostringstream msg;
    msg << "at t = " << t_s << " s the sight line of focal point (" << fp.x_m * 1e3 << ", "
        << fp.z_m * 1e3 << ") mm misses the Earth";
    throw NoSolutionError(msg.str());
  }
  return *s;
}

}  // namespace

Eigen::Vector3d alignmentRate(const GuidanceEnvironment& env, const SpacecraftSample& s,
                              const Eigen::Matrix3d& R_cam_from_ecef, int reference_array) {
  const Camera& cam = env.camera();
  const DetectorArray& arr = cam.arrays.at(reference_array);
  const CameraPose pose{s.ecef.r_m, s.ecef.v_m_s, R_cam_from_ecef};
  const double f = cam.focal_length_m;
  const ImageVelocityLinear c = imvLinear(pose, sightOrThrow(env, pose, arr.centre, s.t_s), f);
  const ImageVelocityLinear l = imvLinear(pose, sightOrThrow(env, pose, arr.left(), s.t_s), f);
  const ImageVelocityLinear r = imvLinear(pose, sightOrThrow(env, pose, arr.right(), s.t_s), f);
  Eigen::Matrix3d m;
  m.row(0) = c.dvz_dw_m.transpose();
  m.row(1) = l.dvx_dw_m.transpose();
  m.row(2) = r.dvx_dw_m.transpose();
  const Eigen::Vector3d rhs(-c.at_zero_rate.vz_m_s, cam.image_speed_m_s - l.at_zero_rate.vx_m_s,
                            cam.image_speed_m_s - r.at_zero_rate.vx_m_s);
  return m.partialPivLu().solve(rhs);
}

Eigen::Quaterniond trackStartAttitude(const GuidanceEnvironment& env, const SpacecraftSample& s,
                                      double pitch_rad, double roll_rad,
                                      std::optional<double> yaw_rad, VerticalKind vertical) {
  const Eigen::Matrix3d R_ecef_from_orb = R_ecef_from_orbital(s, vertical, env.ellipsoid());
  const Eigen::Matrix3d R_orb_from_cam =
      R_orbital_from_cam({pitch_rad, roll_rad, yaw_rad.value_or(0.0)});
  Eigen::Matrix3d R_ecef_from_cam = R_ecef_from_orb * R_orb_from_cam;
  if (!yaw_rad) {
    const Eigen::Vector3d n = R_ecef_from_cam.col(2), a = R_ecef_from_cam.col(0);
    const RayIntersection hit = intersectRay(env.ellipsoid(), s.ecef.r_m, n);
    if (hit.hit != RayHit::Hit) {
      std::ostringstream msg;
      msg << "at t = " << s.t_s << " s the line of sight at pitch " << pitch_rad * kRadToDeg
          << " deg, roll " << roll_rad * kRadToDeg << " deg misses the Earth";
      throw NoSolutionError(msg.str());
    }
    // Exact eq 3.22: Vz(0,0) = 0 for a sight line that does not turn inertially, i.e. a rate
    // relative to the Earth of minus the Earth's rate.
    const Eigen::Vector3d w_perp = -earthAngularVelocityEcef_rad_s();
    const Eigen::Vector3d x = centreYawAxis(n, a, s.ecef.v_m_s, hit.range_m, w_perp);
    R_ecef_from_cam << x, n.cross(x), n;
  }
  return Eigen::Quaterniond(R_ecef_from_cam.transpose()).normalized();
}

AlignmentLaw::AlignmentLaw(const GuidanceEnvironment& env,
                           const Eigen::Quaterniond& q_start_cam_from_ecef, int reference_array,
                           double t0_s, double t1_s, double step_s)
    : RateLaw(step_s), env_(env), reference_array_(reference_array) {
  buildNodes(t0_s, t1_s, toWxyz(q_start_cam_from_ecef));
}

Eigen::Vector3d AlignmentLaw::rate(double t_s, const Eigen::Quaterniond& q) const {
  return alignmentRate(env_, env_.at(t_s), q.toRotationMatrix(), reference_array_);
}

}  // namespace vizir
