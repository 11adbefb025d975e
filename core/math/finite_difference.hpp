// The one five-point central stencil of the project (fourth order): first and second derivatives
// from samples at x - 2h, x - h, (x,) x + h, x + 2h. Weights (1, -8, 0, 8, -1) / 12h and
// (-1, 16, -30, 16, -1) / 12h^2 (Fornberg 1988, Math. Comp. 51, Table 1: truncation error
// h^4 f^(5) / 30 and h^4 f^(6) / 90). T is a scalar or an Eigen vector.
#pragma once

namespace vizir {

template <class T>
T centralFirstDerivative(const T& f_m2, const T& f_m1, const T& f_p1, const T& f_p2, double h) {
  return T((f_m2 - 8.0 * f_m1 + 8.0 * f_p1 - f_p2) / (12.0 * h));
}

template <class T>
T centralSecondDerivative(const T& f_m2, const T& f_m1, const T& f_0, const T& f_p1, const T& f_p2,
                          double h) {
  return T((-f_m2 + 16.0 * f_m1 - 30.0 * f_0 + 16.0 * f_p1 - f_p2) / (12.0 * h * h));
}

}  // namespace vizir
