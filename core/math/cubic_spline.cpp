#include "core/math/cubic_spline.hpp"

#include <algorithm>

#include "core/util/errors.hpp"

namespace vizir {

Eigen::Vector3d endSlope(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& p,
                         bool front) {
  const size_t n = t.size(), m = std::min<size_t>(5, n);
  const size_t b = front ? 0 : n - m;
  const double x = front ? t.front() : t.back();
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  for (size_t i = b; i < b + m; ++i) {  // derivative of the Lagrange basis L_i at x
    double li = 0.0;
    for (size_t j = b; j < b + m; ++j) {
      if (j == i) continue;
      double term = 1.0 / (t[i] - t[j]);
      for (size_t k = b; k < b + m; ++k)
        if (k != i && k != j) term *= (x - t[k]) / (t[i] - t[k]);
      li += term;
    }
    d += li * p[i];
  }
  return d;
}

CubicSpline3::CubicSpline3(std::vector<double> t_s, std::vector<Eigen::Vector3d> p,
                           const Eigen::Vector3d& d0, const Eigen::Vector3d& dn)
    : t_(std::move(t_s)), p_(std::move(p)) {
  const size_t n1 = t_.size();
  if (n1 < 2 || p_.size() != n1) throw InputError("cubic spline: need at least two knots");
  for (size_t k = 1; k < n1; ++k)
    if (!(t_[k] > t_[k - 1])) throw InputError("cubic spline: knot times must increase strictly");
  dp_.assign(n1, Eigen::Vector3d::Zero());
  dp_.front() = d0;
  dp_.back() = dn;
  const size_t m = n1 - 2;  // interior unknowns p'_1 .. p'_{n-1}
  if (m == 0) return;
  // Row i (knot k = i + 1): sub = h_k, diag = 2 (h_{k-1} + h_k), sup = h_{k-1}; the right-hand
  // side R_i goes into dp_[k], then the Thomas algorithm (c: the modified super-diagonal).
  auto hl = [&](size_t i) { return t_[i + 1] - t_[i]; };
  auto hr = [&](size_t i) { return t_[i + 2] - t_[i + 1]; };
  auto diag = [&](size_t i) { return 2.0 * (hl(i) + hr(i)); };
  for (size_t i = 0; i < m; ++i) {
    const size_t k = i + 1;
    const double l = hl(i), r = hr(i);
    dp_[k] = 3.0 * (r * (p_[k] - p_[k - 1]) / l + l * (p_[k + 1] - p_[k]) / r);
  }
  dp_[1] -= hr(0) * d0;  // known end derivatives move to the right-hand side
  dp_[m] -= hl(m - 1) * dn;
  Eigen::Vector3d* x = dp_.data() + 1;  // x[i] = p'_{i+1}
  std::vector<double> c(m, 0.0);
  double beta = diag(0);
  c[0] = m > 1 ? hl(0) / beta : 0.0;
  x[0] /= beta;
  for (size_t i = 1; i < m; ++i) {
    beta = diag(i) - hr(i) * c[i - 1];
    if (i + 1 < m) c[i] = hl(i) / beta;
    x[i] = (x[i] - hr(i) * x[i - 1]) / beta;
  }
  for (size_t i = m - 1; i-- > 0;) x[i] -= c[i] * x[i + 1];
}

Hermite3d CubicSpline3::at(double t_s) const {
  const double t = std::clamp(t_s, t_.front(), t_.back());
  size_t k = static_cast<size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin());
  k = std::clamp<size_t>(k, 1, t_.size() - 1) - 1;
  return cubicHermite(p_[k], dp_[k], p_[k + 1], dp_[k + 1], t_[k + 1] - t_[k], t - t_[k]);
}

}  // namespace vizir
