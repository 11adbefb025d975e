#include "core/earth/ellipsoid.hpp"

#include <cmath>

#include "core/earth/constants.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {
double checkedA(double a_m, double f) {
  if (!(a_m > 0.0) || !std::isfinite(a_m) || !(f >= 0.0 && f < 1.0))
    throw InputError("ellipsoid: need a > 0 and 0 <= f < 1");
  return a_m;
}
}  // namespace

Ellipsoid::Ellipsoid(double a_m, double f) : a_m_(checkedA(a_m, f)), f_(f), geo_(a_m, f) {}

Ellipsoid Ellipsoid::wgs84() { return Ellipsoid(6378137.0, 1.0 / 298.257223563); }
Ellipsoid Ellipsoid::krasovsky() { return Ellipsoid(6378245.0, 1.0 / 298.3); }
Ellipsoid Ellipsoid::fromKind(EllipsoidKind kind) {
  return kind == EllipsoidKind::Krasovsky ? krasovsky() : wgs84();
}

Eigen::Vector3d Ellipsoid::toEcef_m(const Geodetic& g) const {
  double x, y, z;
  geo_.Forward(g.lat_rad * kRadToDeg, g.lon_rad * kRadToDeg, g.h_m, x, y, z);
  return Eigen::Vector3d(x, y, z);
}

Geodetic Ellipsoid::toGeodetic(const Eigen::Vector3d& r) const {
  double lat, lon, h;
  geo_.Reverse(r.x(), r.y(), r.z(), lat, lon, h);
  return Geodetic{lat * kDegToRad, lon * kDegToRad, h};
}

double Ellipsoid::geocentricRadius_m(double lat_rad) const {
  // Surface point (N cos lat, (1 - e2) N sin lat) in the meridian plane.
  const double n = primeVerticalRadius_m(lat_rad);
  return n * std::hypot(std::cos(lat_rad), (1.0 - e2()) * std::sin(lat_rad));
}

double Ellipsoid::primeVerticalRadius_m(double lat_rad) const {
  const double s = std::sin(lat_rad);
  return a_m_ / std::sqrt(1.0 - e2() * s * s);
}

double Ellipsoid::meridionalRadius_m(double lat_rad) const {
  const double s = std::sin(lat_rad);
  const double w2 = 1.0 - e2() * s * s;
  return a_m_ * (1.0 - e2()) / (w2 * std::sqrt(w2));
}

double Ellipsoid::gaussianRadius_m(double lat_rad) const {
  return std::sqrt(meridionalRadius_m(lat_rad) * primeVerticalRadius_m(lat_rad));
}

}  // namespace vizir
