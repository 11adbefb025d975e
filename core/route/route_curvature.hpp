// Curvature of a route on the ground, checked against what the actuators allow (000 §3.5; the
// limit itself is core/control/error_bounds.hpp's routeCurvatureLimit_1_m).
//
// Geodesic curvature kappa_g = (dT/ds) . (n x T), T the unit tangent, n the ellipsoid normal: the
// turning of the route within the surface (zero on an orthodromic route), which is what the
// boresight has to follow. dT/ds by a central difference over 25 m of tangent_ecef (error
// ~(25 m)^2 |T'''| / 6, far below 1e-9 1/m on user routes).
#pragma once

#include <string>

#include "core/earth/ellipsoid.hpp"
#include "core/route/route_curve.hpp"

namespace vizir {

struct CurvatureReport {
  double max_curvature_1_m = 0.0;  ///< max |kappa_g| along the route
  double at_arc_length_m = 0.0;    ///< where it is reached
  Geodetic at;                     ///< its place
};

/// 000 eq 12's range rho for a route: the spacecraft's height over the route's start (its nearest
/// sight), |r_sc| - |r_start|, m.
inline double curvatureRange_m(const Eigen::Vector3d& r_sc_ecef_m, const Eigen::Vector3d& start_ecef_m) {
  return r_sc_ecef_m.norm() - start_ecef_m.norm();
}

/// Geodesic curvature at s (1/m; > 0 turning left, toward n x T).
double geodesicCurvature_1_m(const RouteCurve& curve, const Ellipsoid& earth, double s_m);

/// Max |kappa_g| sampled every `step_m` (and at the ends).
CurvatureReport routeCurvature(const RouteCurve& curve, const Ellipsoid& earth,
                               double step_m = 100.0);

/// NoSolutionError naming the first place (lat, lon in degrees, arc length) where |kappa_g|
/// exceeds the limit, with both values; otherwise the report.
CurvatureReport checkRouteCurvature(const RouteCurve& curve, const Ellipsoid& earth,
                                    double limit_1_m, double step_m = 100.0);

}  // namespace vizir
