#include "core/guidance/local_orbital_frame.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "core/earth/ellipsoid_normal.hpp"

namespace vizir {

Eigen::Matrix3d R_ecef_from_orbital(const SpacecraftSample& s, VerticalKind vertical,
                                    const Ellipsoid& earth) {
  Eigen::Vector3d up = s.ecef.r_m.normalized();
  if (vertical == VerticalKind::Geodetic) {
    const Geodetic g = earth.toGeodetic(s.ecef.r_m);
    up = ellipsoidNormalEcef(g.lat_rad, g.lon_rad);
  }
  const Eigen::Vector3d h_ecef = s.R_ecef_from_eci * s.eci.r_m.cross(s.eci.v_m_s);
  const Eigen::Vector3d x = h_ecef.cross(up).normalized();
  Eigen::Matrix3d R;
  R << x, up, x.cross(up);
  return R;
}

}  // namespace vizir
