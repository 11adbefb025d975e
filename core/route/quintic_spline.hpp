// An interpolating quintic spline in R^3 through points p_0..p_n at knots u_0 < ... < u_n: on
// each interval a quintic Hermite polynomial in (p, p', p''), with p', p'' at the knots chosen so
// that p''' and p'''' are continuous too (C4, hence the C3 route 000 §2 asks for) and
// p''' = p'''' = 0 at both ends (the natural quintic spline). One dense solve of 2(n+1) unknowns
// per coordinate, done once; user routes have few points.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

namespace vizir {

class QuinticSpline {
 public:
  /// At least three points, knots strictly increasing. Throws std::invalid_argument.
  QuinticSpline(const std::vector<double>& knots, const std::vector<Eigen::Vector3d>& points);
  double firstKnot() const { return u_.front(); }
  double lastKnot() const { return u_.back(); }
  /// Value and derivatives at u; outside the knots, the end intervals' polynomials continue.
  Eigen::Vector3d value(double u) const;
  Eigen::Vector3d derivative(double u, int order) const;

 private:
  size_t interval(double u) const;
  std::vector<double> u_;
  std::vector<std::array<Eigen::Vector3d, 6>> c_;  ///< coefficients in s = (u - u_i) / h
};

}  // namespace vizir
