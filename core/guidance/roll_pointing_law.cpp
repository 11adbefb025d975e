#include "core/guidance/roll_pointing_law.hpp"

#include <sstream>

#include "core/earth/ray_ellipsoid.hpp"
#include "core/guidance/local_orbital_frame.hpp"
#include "core/guidance/program_angles.hpp"
#include "core/math/angles.hpp"
#include "core/util/errors.hpp"

namespace vizir {

RollPointingLaw::RollPointingLaw(const GuidanceEnvironment& env, double roll_rad, double t0_s,
                                 double t1_s, VerticalKind vertical)
    : env_(env), roll_rad_(roll_rad), t0_s_(t0_s), t1_s_(t1_s), vertical_(vertical) {}

Eigen::Matrix3d RollPointingLaw::R_ecef_from_cam(double t_s) const {
  return R_ecef_from_orbital(env_.at(t_s), vertical_, env_.ellipsoid()) *
         R_orbital_from_cam({0.0, roll_rad_, 0.0});
}

Eigen::Quaterniond RollPointingLaw::q_cam_from_ecef(double t_s) const {
  return Eigen::Quaterniond(R_ecef_from_cam(t_s).transpose()).normalized();
}

std::optional<GroundTarget> RollPointingLaw::target(double t_s) const {
  const SpacecraftSample s = env_.at(t_s);
  const RayIntersection hit = intersectRay(env_.ellipsoid(), s.ecef.r_m, R_ecef_from_cam(t_s).col(2));
  if (hit.hit != RayHit::Hit) {
    std::ostringstream msg;
    msg << "at t = " << t_s << " s the line of sight at roll " << roll_rad_ * kRadToDeg
        << " deg misses the Earth";
    throw NoSolutionError(msg.str());
  }
  GroundTarget g;
  g.point_ecef_m = hit.point_ecef_m;
  g.range_m = hit.range_m;
  return g;
}

}  // namespace vizir
