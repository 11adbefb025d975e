#include "core/earth/moon.hpp"

#include <erfa.h>
#include <erfam.h>

namespace vizir {

Eigen::Vector3d moonPositionEci_m(const JulianDate2& tt) {
  double pv[2][3];
  eraMoon98(tt.jd1, tt.jd2, pv);  // au, au/d, GCRS
  return Eigen::Vector3d(pv[0][0], pv[0][1], pv[0][2]) * ERFA_DAU;
}

Eigen::Vector3d moonDirectionFrom(const Eigen::Vector3d& r_eci_m, const JulianDate2& tt) {
  return (moonPositionEci_m(tt) - r_eci_m).normalized();
}

}  // namespace vizir
