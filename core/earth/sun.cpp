#include "core/earth/sun.hpp"

#include <cmath>
#include <erfa.h>

#include "core/earth/constants.hpp"

namespace vizir {

Eigen::Vector3d sunDirectionEci(const JulianDate2& tt) {
  double pvh[2][3], pvb[2][3];
  eraEpv00(tt.jd1, tt.jd2, pvh, pvb);  // status 1 (outside 1900-2100) is only a warning
  // pvh[0] is the Earth's heliocentric position: the Sun is at minus it.
  return -Eigen::Vector3d(pvh[0][0], pvh[0][1], pvh[0][2]).normalized();
}

double sunRightAscension_rad(const JulianDate2& tt) {
  const Eigen::Vector3d s = sunDirectionEci(tt);
  const double ra = std::atan2(s.y(), s.x());
  return ra < 0 ? ra + 2.0 * kPi : ra;
}

}  // namespace vizir
