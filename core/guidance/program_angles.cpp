#include "core/guidance/program_angles.hpp"

#include <algorithm>
#include <cmath>

namespace vizir {
namespace {

// Camera -> seed program coordinates: seed (x, y, z) = (X, -Z, Y).
Eigen::Matrix3d seedFromCam() {
  Eigen::Matrix3d m;
  m << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  return m;
}

}  // namespace

Eigen::Matrix3d seedProgramMatrix(const ProgramAngles& g) {
  const double ca = std::cos(g.pitch_rad), sa = std::sin(g.pitch_rad);
  const double cb = std::cos(g.roll_rad), sb = std::sin(g.roll_rad);
  const double cp = std::cos(g.yaw_rad), sp = std::sin(g.yaw_rad);
  Eigen::Matrix3d a;
  a << ca * cp - sa * sb * sp, -sa * cb, ca * sp + sa * sb * cp,  //
      sa * cp + ca * sb * sp, ca * cb, sa * sp - ca * sb * cp,    //
      -cb * sp, sb, cb * cp;
  return a;
}

Eigen::Matrix3d R_orbital_from_cam(const ProgramAngles& angles) {
  return seedProgramMatrix(angles) * seedFromCam();
}

ProgramAngles programAnglesFrom(const Eigen::Matrix3d& R) {
  const Eigen::Matrix3d a = R * seedFromCam().transpose();
  ProgramAngles g;
  g.roll_rad = std::asin(std::clamp(a(2, 1), -1.0, 1.0));
  g.pitch_rad = std::atan2(-a(0, 1), a(1, 1));
  g.yaw_rad = std::atan2(-a(2, 0), a(2, 2));
  return g;
}

}  // namespace vizir
