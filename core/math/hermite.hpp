// Hermite interpolation on one interval [0, h] of a vector function from its values and
// derivatives at both ends (Burden & Faires, Numerical Analysis, §3.4; basis written out below).
#pragma once

#include <Eigen/Core>
#include <array>

namespace vizir {

/// The one quintic Hermite basis of the project: coefficients c_0..c_5 of p(u) = sum c_k u^k on
/// u in [0, 1] with p(0) = p0, p'(0) = d0, p''(0) = s0, p(1) = p1, p'(1) = d1, p''(1) = s1, the
/// derivatives taken in u (on an interval of length h, d/du = h d/dt). T is a scalar or a fixed
/// Eigen vector (ephemerides, quaternion tracks, MRP slews, route splines).
template <class T>
std::array<T, 6> quinticHermiteCoefficients(const T& p0, const T& d0, const T& s0, const T& p1,
                                            const T& d1, const T& s1) {
  const T dp = p1 - p0;
  return {p0,
          d0,
          T(0.5 * s0),
          T(10.0 * dp - 6.0 * d0 - 4.0 * d1 - 1.5 * s0 + 0.5 * s1),
          T(-15.0 * dp + 8.0 * d0 + 7.0 * d1 + 1.5 * s0 - s1),
          T(6.0 * dp - 3.0 * (d0 + d1) - 0.5 * s0 + 0.5 * s1)};
}

/// d^order/du^order of sum_{k <= 5} c_k u^k at u (Horner; order 0 to 5), in u: divide by
/// h^order for the derivative in t.
template <class T>
T quinticDerivativeInU(const std::array<T, 6>& c, double u, int order) {
  auto falling = [order](int k) {  // k (k - 1) ... (k - order + 1)
    double f = 1.0;
    for (int j = 0; j < order; ++j) f *= k - j;
    return f;
  };
  T out = falling(5) * c[5];
  for (int k = 4; k >= order; --k) out = out * u + falling(k) * c[k];
  return out;
}

/// Value, first and second derivative of an interpolant at one time.
struct Hermite3d {
  Eigen::Vector3d p, dp, ddp;
};

/// Quintic Hermite through (p, p', p'') at s = 0 and s = h, evaluated at s in [0, h]
/// (error O(h^6 |p^(6)|)). With p = r, p' = v, p'' = a it is C2 across intervals.
Hermite3d quinticHermite(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0,
                         const Eigen::Vector3d& a0, const Eigen::Vector3d& p1,
                         const Eigen::Vector3d& v1, const Eigen::Vector3d& a1, double h, double s);

/// Cubic Hermite through (p, p') at s = 0 and s = h (error O(h^4 |p''''|)); ddp is the cubic's
/// second derivative (linear in s, discontinuous across intervals).
Hermite3d cubicHermite(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0,
                       const Eigen::Vector3d& p1, const Eigen::Vector3d& v1, double h, double s);

}  // namespace vizir
