// The orbital frame a track route's angles refer to, in ECEF axes: Y_o up, X_o forward in the
// orbit plane (perpendicular to Y_o), Z_o = X_o x Y_o (002 §2.1). "Up" is the geocentric radius
// (the seed's definition) or the ellipsoid normal through the spacecraft (geodetic vertical).
#pragma once

#include <Eigen/Core>

#include "core/earth/ellipsoid.hpp"
#include "core/earth/geodetic_types.hpp"
#include "core/guidance/guidance_environment.hpp"

namespace vizir {

/// Columns X_o, Y_o, Z_o in ECEF: v_ecef = R v_orbital.
Eigen::Matrix3d R_ecef_from_orbital(const SpacecraftSample& s, VerticalKind vertical,
                                    const Ellipsoid& earth);

}  // namespace vizir
