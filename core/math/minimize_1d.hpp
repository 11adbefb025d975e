// One-dimensional minimisation: Brent's method (parabolic steps safeguarded by golden
// sections; R. P. Brent, Algorithms for Minimization without Derivatives, 1973, ch. 5) and a
// downhill bracket search around a first guess.
#pragma once

#include <functional>

namespace vizir {

struct Minimum1d {
  double x = 0.0;
  double f = 0.0;
};

/// Minimum of f on [a, b] to within `tol` in x.
Minimum1d brentMinimize(const std::function<double(double)>& f, double a, double b, double tol);

/// The local minimum nearest x0: steps of `step` downhill (at most `max_span` away) to bracket
/// it, then Brent to `tol`.
Minimum1d localMinimum(const std::function<double(double)>& f, double x0, double step,
                       double max_span, double tol);

}  // namespace vizir
