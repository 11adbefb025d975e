// A `curve` route (000 §2: "a three-times continuously differentiable curve r_p(p)"): the
// natural quintic spline (C4) through the user's points in ECEF, chord-length knots, each of its
// points moved along the ellipsoid normal to the route height H (a smooth map near the surface,
// so the route stays C4), re-parameterised by its own arc length s.
//
// Arc length: 5-point Gauss-Legendre on panels of at most 2 km (error ~1e-12 m per panel for
// these curves); s -> spline parameter u by Newton on the same quadrature, so point_ecef_m(s)
// is exact to rounding and tangent_ecef(s) = r'(u) / |r'(u)| is the analytic unit tangent.
// Beyond [0, length] the end polynomials continue (smoothly: the route-following law's
// differentiation stencils look a few metres past the ends; a clamp would halve the rate there).
// r'(u) is the spline's derivative carried through the projection: with the orthogonal
// geodetic basis (e_lat, e_lon, n) at the projected point, X' -> (M + H)/(M + h) (e_lat . X')
// e_lat + (N + H)/(N + h) (e_lon . X') e_lon, M, N the radii of curvature and h the height of X.
#pragma once

#include <memory>
#include <vector>

#include "core/earth/ellipsoid.hpp"
#include "core/earth/geodetic_types.hpp"
#include "core/route/quintic_spline.hpp"
#include "core/route/route_curve.hpp"

namespace vizir {

class SplineRoute : public RouteCurve {
 public:
  /// Three points or more (radians), consecutive points at least 1 m apart (InputError).
  SplineRoute(const Ellipsoid& earth, const std::vector<Geodetic>& points, double height_m);
  static std::shared_ptr<SplineRoute> fromDegrees(const Ellipsoid& earth,
                                                  const std::vector<LatLonDeg>& points,
                                                  double height_m);
  double length_m() const override { return s_.back(); }
  Eigen::Vector3d point_ecef_m(double s_m) const override;
  Eigen::Vector3d tangent_ecef(double s_m) const override;
  double height_m() const override { return height_m_; }
  /// Arc length at the i-th user point.
  double arcLengthOfPoint(size_t i) const;

 private:
  Eigen::Vector3d project(const Eigen::Vector3d& x) const;
  Eigen::Vector3d dr_du(double u) const;
  double parameterAt(double s_m) const;
  double integrate(double u0, double u1) const;
  const Ellipsoid& earth_;
  double height_m_;
  std::vector<double> knots_;
  QuinticSpline spline_;
  std::vector<double> u_, s_;  ///< panel ends: parameter and arc length
};

}  // namespace vizir
