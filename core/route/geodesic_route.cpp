#include "core/route/geodesic_route.hpp"

#include <algorithm>
#include <cmath>

#include "core/earth/constants.hpp"
#include "core/math/finite_difference.hpp"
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
  if (height_m_ == 0.0) {
    // On the surface the geodesic's unit tangent is the azimuth direction in the local
    // north-east plane, exact to rounding (noise ~1e-16: guidance rates are differentiated).
    double azi = 0.0;
    const Geodetic g = geodeticAt(s_m, &azi);
    const double sl = std::sin(g.lat_rad), cl = std::cos(g.lat_rad);
    const double so = std::sin(g.lon_rad), co = std::cos(g.lon_rad);
    const Eigen::Vector3d north(-sl * co, -sl * so, cl), east(-so, co, 0.0);
    return std::cos(azi) * north + std::sin(azi) * east;
  }
  // Lifted curve: fourth-order central difference over 50 m (truncation ~(ds/R)^4, rounding
  // ~2e-11 in direction).
  const double ds = 50.0;
  return centralFirstDerivative(point_ecef_m(s_m - 2 * ds), point_ecef_m(s_m - ds),
                                point_ecef_m(s_m + ds), point_ecef_m(s_m + 2 * ds), ds);
}

}  // namespace vizir
