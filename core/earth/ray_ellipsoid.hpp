// Exact intersection of a sight ray with the Earth ellipsoid, 000 eqs 10-11 (doc/models.md §1.5):
// scale ECEF by diag(1/a, 1/a, 1/b) so the ellipsoid becomes the unit sphere, then solve
//   |o' + l d'|^2 = 1,  i.e.  A l^2 + B l + C = 0,  A = d'.d', B = 2 o'.d', C = o'.o' - 1,
// where l is the ray parameter (range = l |d|). No real root: Miss (not looking at the Earth);
// a double root: Horizon (the ray grazes the limb); two roots: Hit at the nearer one ahead of
// the origin. The result is never NaN; no hit is a value, not an exception.
//
// Tangency tolerance: with d' normalised, disc/(4A) = 1 - dist'^2, dist' the distance of the
// line from the centre in unit-sphere units. |1 - dist'^2| <= kHorizonTolerance (1e-10, i.e.
// the line passes within ~0.3 mm of the limb for the Earth) counts as Horizon.
//
// A raised ellipsoid (route height h, 002 §2.2.9) uses semi-axes (a + h, b + h). That is not the
// surface of constant geodetic height h; the geodetic height of the hit point differs from h by
// up to ~1.4e-6 h (of order h e^2 / 5, mid latitudes): measured (tests/core/earth/
// ellipsoid_test.cpp) 1.4 mm at h = 1 km and 1.4 cm at h = 10 km. On the ellipsoid itself (h = 0) the hit point's geodetic
// height is 0 to ~3e-9 m.
// An origin on or inside the (raised) ellipsoid throws NoSolutionError: a sight ray from below the
// surface has no meaning here.
#pragma once

#include <Eigen/Core>

#include "core/earth/ellipsoid.hpp"

namespace vizir {

enum class RayHit { Hit, Horizon, Miss };

struct RayIntersection {
  RayHit hit = RayHit::Miss;
  Eigen::Vector3d point_ecef_m = Eigen::Vector3d::Zero();  ///< zero on Miss
  double range_m = 0.0;                                    ///< origin -> point; 0 on Miss
};

constexpr double kHorizonTolerance = 1e-10;

/// origin and direction in ECEF, metres; direction need not be unit (zero throws InputError).
RayIntersection intersectRay(const Ellipsoid& earth, const Eigen::Vector3d& origin_ecef_m,
                             const Eigen::Vector3d& direction_ecef, double height_m = 0.0);

}  // namespace vizir
