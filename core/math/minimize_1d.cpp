#include "core/math/minimize_1d.hpp"

#include <cmath>
#include <utility>

namespace vizir {

Minimum1d brentMinimize(const std::function<double(double)>& f, double a, double b, double tol) {
  const double cgold = 0.3819660112501051;
  double x = a + cgold * (b - a), w = x, v = x;
  double fx = f(x), fw = fx, fv = fx;
  double d = 0.0, e = 0.0;
  for (int iter = 0; iter < 200; ++iter) {
    const double xm = 0.5 * (a + b);
    const double tol1 = tol * 0.5 + 1e-15 * std::abs(x), tol2 = 2.0 * tol1;
    if (std::abs(x - xm) <= tol2 - 0.5 * (b - a)) break;
    bool golden = true;
    if (std::abs(e) > tol1) {
      double r = (x - w) * (fx - fv), q = (x - v) * (fx - fw), p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0) p = -p;
      q = std::abs(q);
      const double etemp = e;
      e = d;
      if (std::abs(p) < std::abs(0.5 * q * etemp) && p > q * (a - x) && p < q * (b - x)) {
        d = p / q;
        const double u = x + d;
        if (u - a < tol2 || b - u < tol2) d = xm >= x ? tol1 : -tol1;
        golden = false;
      }
    }
    if (golden) {
      e = (x >= xm ? a : b) - x;
      d = cgold * e;
    }
    const double u = std::abs(d) >= tol1 ? x + d : x + (d >= 0 ? tol1 : -tol1);
    const double fu = f(u);
    if (fu <= fx) {
      (u >= x ? a : b) = x;
      v = w, fv = fw, w = x, fw = fx, x = u, fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw, w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  return {x, fx};
}

Minimum1d localMinimum(const std::function<double(double)>& f, double x0, double step,
                       double max_span, double tol) {
  const double f0 = f(x0);
  const double fp = f(x0 + step), fm = f(x0 - step);
  if (f0 <= fp && f0 <= fm) return brentMinimize(f, x0 - step, x0 + step, tol);
  const double dir = fp < fm ? 1.0 : -1.0;
  double prev = x0, cur = x0 + dir * step, fcur = std::min(fp, fm);
  while (std::abs(cur - x0) < max_span) {
    const double next = cur + dir * step, fnext = f(next);
    if (fnext > fcur) {
      const double lo = std::min(prev, next), hi = std::max(prev, next);
      return brentMinimize(f, lo, hi, tol);
    }
    prev = cur, cur = next, fcur = fnext;
  }
  return {cur, fcur};
}

}  // namespace vizir
