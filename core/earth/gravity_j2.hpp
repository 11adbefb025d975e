// Point mass + J2 gravity (Vallado 4th ed. eq 8-30, with the zonal axis a general unit vector):
//   a = -mu r / r^3 - (3/2) J2 mu Re^2 / r^5 [ (1 - 5 z^2/r^2) r + 2 z p ],  z = r . p,
// p the Earth's rotation pole (CIP) in the same axes as r. With p = (0, 0, 1) this is the
// textbook component form (x (1 - 5z^2/r^2), y (1 - 5z^2/r^2), z (3 - 5z^2/r^2)).
#pragma once

#include <Eigen/Core>

namespace vizir {

struct GravityJ2 {
  double mu_m3_s2;
  double j2;        ///< 0 gives pure two-body
  double radius_m;  ///< reference radius of J2
  Eigen::Vector3d pole = Eigen::Vector3d::UnitZ();

  Eigen::Vector3d acceleration_m_s2(const Eigen::Vector3d& r_m) const;
};

}  // namespace vizir
