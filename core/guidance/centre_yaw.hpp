// The yaw about the boresight that zeroes the transverse IMV at the centre of the field.
//
// At the centre (x = z = 0) the exact IMV (image_motion.hpp) gives Vz = f (u_y / depth - w_x):
// it does not depend on the rate about the boresight. With the boresight n fixed and the rate
// known up to its n component (w = w_perp + k n), Vz = 0 reads (Y . u) / depth = X . w_perp.
// Writing X = cos(phi) a + sin(phi) b, Y = n x X = cos(phi) b - sin(phi) a, b = n x a:
//   tan(phi) = (b.u / depth - a.w_perp) / (a.u / depth + b.w_perp),
// of the two roots the one with X . u > 0 (the image then runs along +X).
//  - w_perp = 0: a line of sight that does not turn relative to the Earth... see callers.
//  - seed 002 eq 3.22 is the case "line of sight inertially fixed", W_zp = 0.
#pragma once

#include <Eigen/Core>

namespace vizir {

/// Unit X axis (same frame as the inputs) for boresight n (unit), reference direction a (unit,
/// perpendicular to n), camera velocity u relative to the ground point, depth of the point on
/// the boresight, and the rate of the camera relative to the ground frame less its n component.
Eigen::Vector3d centreYawAxis(const Eigen::Vector3d& n, const Eigen::Vector3d& a,
                              const Eigen::Vector3d& u, double depth_m,
                              const Eigen::Vector3d& w_perp);

}  // namespace vizir
