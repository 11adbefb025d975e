// C2 cubic spline of a 3-vector function with clamped end derivatives (001, "animation":
// Hermite cubics F1..F4 on each segment, the knot derivatives p'_k from the tridiagonal
// system Q P' = R solved once). 001 prints the uniform-step system (rows 1 4 1,
// R_k = 3 (p_{k+1} - p_{k-1}) / T_i); telemetry times are not always uniform, so we solve the
// general form (de Boor, A Practical Guide to Splines, ch. IV, eq. 10), which reduces to 001's
// rows for equal steps:
//   h_k p'_{k-1} + 2 (h_{k-1} + h_k) p'_k + h_{k-1} p'_{k+1}
//       = 3 [h_k (p_k - p_{k-1}) / h_{k-1} + h_{k-1} (p_{k+1} - p_k) / h_k],
// h_k = t_{k+1} - t_k, with p'_0, p'_n given. The matrix is strictly diagonally dominant, so the
// Thomas algorithm (Gauss elimination without pivoting) is stable; it runs in the knot
// derivatives' own storage, the rows made from the knot times as it goes (a day of knots needs
// one more array, not five). Build O(n), evaluation O(log n). Error O(h^4 |p''''|).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/math/hermite.hpp"

namespace vizir {

/// Derivative at t[0] (front) or t[n-1] of the polynomial through the first (or last) 5 points
/// (fewer if there are fewer): an O(h^4) end slope for clamping when the data carry no derivative.
Eigen::Vector3d endSlope(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& p,
                         bool front);

class CubicSpline3 {
 public:
  CubicSpline3() = default;
  /// Knots strictly increasing, at least two, else InputError. d0, dn: end derivatives.
  CubicSpline3(std::vector<double> t_s, std::vector<Eigen::Vector3d> p,
               const Eigen::Vector3d& d0, const Eigen::Vector3d& dn);
  /// Value and derivatives at t (clamped to [t0, tn]).
  Hermite3d at(double t_s) const;
  double t0_s() const { return t_.front(); }
  double t1_s() const { return t_.back(); }
  bool empty() const { return t_.empty(); }
  const std::vector<Eigen::Vector3d>& knotDerivatives() const { return dp_; }

 private:
  std::vector<double> t_;
  std::vector<Eigen::Vector3d> p_, dp_;
};

}  // namespace vizir
