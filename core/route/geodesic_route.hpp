// An orthodromic route: the geodesic between two points of the ellipsoid (GeographicLib
// GeodesicLine, Karney 2013, accurate to 15 nm), lifted to the route height along the
// ellipsoid normal, parameterised by the geodesic's arc length on the ellipsoid. The line is
// built once and sampled cheaply, as GeographicLib recommends.
#pragma once

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/GeodesicLine.hpp>

#include "core/earth/ellipsoid.hpp"
#include "core/route/route_curve.hpp"

namespace vizir {

class GeodesicRoute : public RouteCurve {
 public:
  /// Points as geodetic (lat, lon) in radians; height above the ellipsoid in metres.
  GeodesicRoute(const Ellipsoid& earth, double lat1_rad, double lon1_rad, double lat2_rad,
                double lon2_rad, double height_m);
  double length_m() const override { return length_m_; }
  Eigen::Vector3d point_ecef_m(double s_m) const override;
  /// Exact unit tangent on the surface; a fourth-order difference for a height.
  Eigen::Vector3d tangent_ecef(double s_m) const override;
  double height_m() const override { return height_m_; }
  /// Geodetic position at s (radians) and forward azimuth (radians, clockwise from north).
  Geodetic geodeticAt(double s_m, double* azimuth_rad = nullptr) const;

 private:
  const Ellipsoid& earth_;
  GeographicLib::Geodesic geodesic_;
  GeographicLib::GeodesicLine line_;
  double length_m_;
  double height_m_;
};

}  // namespace vizir
