// The Earth ellipsoid: geodetic <-> ECEF (GeographicLib::Geocentric, Karney 2011: exact to
// rounding at any height) and local radii for the seeds' local sphere R3 (002 §2.2).
// Angles in radians, lengths in metres; latitude is geodetic, longitude east, h above the ellipsoid.
#pragma once

#include <Eigen/Core>
#include <GeographicLib/Geocentric.hpp>

#include "core/earth/geodetic_types.hpp"

namespace vizir {

struct Geodetic {
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  double h_m = 0.0;
};

class Ellipsoid {
 public:
  /// a: equatorial radius, f: flattening (0 <= f < 1; 0 is a sphere). Throws InputError otherwise.
  Ellipsoid(double a_m, double f);
  static Ellipsoid wgs84();      ///< a = 6378137 m, f = 1/298.257223563
  static Ellipsoid krasovsky();  ///< a = 6378245 m, f = 1/298.3 (000 uses it; doc/formats.md §1.6)
  static Ellipsoid fromKind(EllipsoidKind kind);

  double a_m() const { return a_m_; }
  double b_m() const { return a_m_ * (1.0 - f_); }  ///< polar semi-axis
  double f() const { return f_; }
  double e2() const { return f_ * (2.0 - f_); }     ///< first eccentricity squared

  Eigen::Vector3d toEcef_m(const Geodetic& g) const;
  Geodetic toGeodetic(const Eigen::Vector3d& r_ecef_m) const;

  /// Geocentric distance of the surface point (h = 0) at geodetic latitude lat, m.
  double geocentricRadius_m(double lat_rad) const;
  /// Meridional radius of curvature M = a (1 - e2) / (1 - e2 sin^2 lat)^(3/2), m.
  double meridionalRadius_m(double lat_rad) const;
  /// Prime-vertical radius of curvature N = a / sqrt(1 - e2 sin^2 lat), m.
  double primeVerticalRadius_m(double lat_rad) const;
  /// Gaussian mean radius of curvature sqrt(M N): the radius of the osculating sphere that best
  /// fits the surface around the point in every direction; use as 002's local sphere R3.
  double gaussianRadius_m(double lat_rad) const;

 private:
  double a_m_, f_;
  GeographicLib::Geocentric geo_;
};

}  // namespace vizir
