// The geodetic vocabulary that geometry and the scenario share: which ellipsoid, which vertical,
// a point in degrees. Plain values with no dependencies, so that core/earth and the layers above
// it need not know the scenario file (core/mission/mission.hpp composes them).
#pragma once

namespace vizir {

/// Geodetic point, latitude then longitude (GeographicLib order), degrees.
struct LatLonDeg {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

enum class EllipsoidKind { Wgs84, Krasovsky };

/// The "up" of a track route's orbital frame: the geocentric radius (002 §2.1, the default) or
/// the ellipsoid normal (geodetic nadir, as Orekit's NadirPointing).
enum class VerticalKind { Geocentric, Geodetic };

}  // namespace vizir
