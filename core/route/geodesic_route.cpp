#include "core/route/geodesic_route.hpp"

#include <algorithm>

#include "core/earth/constants.hpp"
#include "core/util/errors.hpp"

namespace vizir {

GeodesicRoute::GeodesicRoute(const Ellipsoid& earth, double lat1_rad, double lon1_rad,
                             double lat2_rad, double lon2_rad, double height_m)
    : earth_(earth),
      geodesic_(earth.a_m(), earth.f()),
      line_(geodesic_.InverseLine(lat1_rad * kRadToDeg, lon1_rad * kRadToDeg, lat2_rad * kRadToDeg,
                                  lon2_rad * kRadToDeg)),
      length_m_(line_.Distance()),
      height_m_(height_m) {
  if (!(length_m_ > 1.0)) throw InputError("the route's end points are less than 1 m apart");
}

Geodetic GeodesicRoute::geodeticAt(double s_m, double* azimuth_rad) const {
  double lat_deg = 0, lon_deg = 0, azi_deg = 0;
  line_.Position(s_m, lat_deg, lon_deg, azi_deg);
  if (azimuth_rad) *azimuth_rad = azi_deg * kDegToRad;
  return {lat_deg * kDegToRad, lon_deg * kDegToRad, height_m_};
}

Eigen::Vector3d GeodesicRoute::point_ecef_m(double s_m) const {
  return earth_.toEcef_m(geodeticAt(s_m));
}

Eigen::Vector3d GeodesicRoute::tangent_ecef(double s_m) const {
  const double ds = 0.5;
  return (point_ecef_m(s_m + ds) - point_ecef_m(s_m - ds)) / (2.0 * ds);
}

}  // namespace vizir
