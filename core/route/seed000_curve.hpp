// The explicit ground route of seed 000 §4, eq 13:
//   phi = pi/2 - k p,   lambda = a sin(l p) / sin(k p),
// with the seed's point on the ellipsoid (its formula for r_p):
//   r_p(p) = h(phi) (cos lambda cos phi, sin lambda cos phi, sin phi),
//   h(phi) = 1 / sqrt(cos^2 phi / a_e^2 + sin^2 phi / b_e^2),
// i.e. phi is the GEOCENTRIC latitude of a point on the ellipsoid's surface (h(phi) is the
// ellipsoid's radius in that direction) and lambda its ECEF longitude, in radians. The seed uses
// the Krasovsky ellipsoid and a = 0.05, k = 100, l = 1000 (l = 3000 for the high-curvature
// case). It gives no parameter range: p -> 0 is the North Pole (the limit lambda = a l / k),
// and p grows southward; near the pole the route swings a_e a sin(l p) (about 319 km) to either
// side of the meridian lambda = 0 with wavelength 2 pi a_e k / l along it, so its ground curvature
// peaks at about a (l/k)^2 / a_e: 7.8e-7 1/m for l = 1000 (000: "under 1e-6"), 7.1e-6 for 3000.
//
// Parameterised here by arc length s on [0, length] of the window [p0, p1] (0 < p0 < p1 <
// pi/k): s(p) is the integral of |dr/dp| (5-point Gauss-Legendre on 4000 panels, tabulated),
// inverted by Newton's method on that integral; the tangent dr/ds = r'(p)/|r'(p)| is analytic.
#pragma once

#include <vector>

#include "core/earth/ellipsoid.hpp"
#include "core/route/route_curve.hpp"
#include "core/util/errors.hpp"

namespace vizir {

struct Seed000CurveParams {
  double a = 0.05;
  double l = 1000.0;
  double k = 100.0;
  double p0 = 1.2e-3;  ///< window start
  double p1 = 2.0e-3;  ///< window end
};

class Seed000Curve : public RouteCurve {
 public:
  /// Throws InputError unless 0 < p0 < p1 < pi / k.
  Seed000Curve(const Ellipsoid& earth, const Seed000CurveParams& params);
  double length_m() const override { return s_nodes_.back(); }
  /// Extrapolated beyond [0, length] (see parameterAt).
  Eigen::Vector3d point_ecef_m(double s_m) const override;
  Eigen::Vector3d tangent_ecef(double s_m) const override;
  double height_m() const override { return 0.0; }

  /// The seed's r_p(p) and dr_p/dp (analytic), ECEF.
  Eigen::Vector3d pointAtParameter(double p) const;
  Eigen::Vector3d derivativeAtParameter(double p) const;
  /// The parameter p at arc length s. Not clamped: RouteFollowingLaw looks a little before
  /// s = 0 and after the end (its stencils), where the curve continues (0 < p < pi/k).
  double parameterAt(double s_m) const;

 private:
  double arcLengthBetween(double pa, double pb) const;  ///< Gauss-Legendre, one panel
  double a_e_, b_e_;
  Seed000CurveParams c_;
  std::vector<double> p_nodes_, s_nodes_;
};

}  // namespace vizir
