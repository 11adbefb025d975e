// The outward normal of the ellipsoid (the geodetic vertical, "up") at geodetic latitude and
// longitude, ECEF axes: (cos lat cos lon, cos lat sin lon, sin lat) by the definition of geodetic
// latitude (Torge & Mueller, Geodesy, 4th ed., eq. 4.19). The same at any height above the point.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace vizir {

inline Eigen::Vector3d ellipsoidNormalEcef(double lat_rad, double lon_rad) {
  return {std::cos(lat_rad) * std::cos(lon_rad), std::cos(lat_rad) * std::sin(lon_rad),
          std::sin(lat_rad)};
}

}  // namespace vizir
