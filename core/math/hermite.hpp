// Hermite interpolation on one interval [0, h] of a vector function from its values and
// derivatives at both ends (Burden & Faires, Numerical Analysis, §3.4; basis written out below).
#pragma once

#include <Eigen/Core>

namespace vizir {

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
