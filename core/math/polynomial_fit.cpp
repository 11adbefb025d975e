#include "core/math/polynomial_fit.hpp"

#include <algorithm>

#include <Eigen/QR>

namespace vizir {

// Horner's scheme per column, coefficient by coefficient (column-major coeffs: column j's
// degree + 1 coefficients are contiguous); no temporary vectors.
void PolynomialFit::value(double t_s, Eigen::VectorXd& out) const {
  const double u = (t_s - t_mid_s) / half_span_s;
  const Eigen::Index n = coeffs.rows(), m = coeffs.cols();
  out.resize(m);
  for (Eigen::Index j = 0; j < m; ++j) {
    const double* c = coeffs.data() + j * n;
    double v = c[n - 1];
    for (Eigen::Index k = n - 2; k >= 0; --k) v = v * u + c[k];
    out[j] = v;
  }
}

Eigen::VectorXd PolynomialFit::value(double t_s) const {
  Eigen::VectorXd out;
  value(t_s, out);
  return out;
}

Eigen::VectorXd PolynomialFit::derivative(double t_s) const {
  const double u = (t_s - t_mid_s) / half_span_s;
  const Eigen::Index n = coeffs.rows(), m = coeffs.cols();
  Eigen::VectorXd out(m);
  for (Eigen::Index j = 0; j < m; ++j) {
    const double* c = coeffs.data() + j * n;
    double v = 0.0;
    for (Eigen::Index k = n - 1; k >= 1; --k) v = v * u + double(k) * c[k];
    out[j] = v / half_span_s;
  }
  return out;
}

PolynomialFit fitPolynomial(const std::vector<double>& t_s, const Eigen::MatrixXd& y,
                            const std::vector<char>& use, int degree) {
  PolynomialFit fit;
  const Eigen::Index n = static_cast<Eigen::Index>(t_s.size());
  const auto used = static_cast<Eigen::Index>(std::count(use.begin(), use.end(), 1));
  const int deg = static_cast<int>(std::max<Eigen::Index>(0, std::min<Eigen::Index>(degree, used - 1)));
  fit.t_mid_s = 0.5 * (t_s.front() + t_s.back());
  fit.half_span_s = std::max(0.5 * (t_s.back() - t_s.front()), 1e-9);
  Eigen::MatrixXd a(used, deg + 1), b(used, y.cols());
  Eigen::Index r = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!use[static_cast<size_t>(i)]) continue;
    const double u = (t_s[static_cast<size_t>(i)] - fit.t_mid_s) / fit.half_span_s;
    double p = 1.0;
    for (int k = 0; k <= deg; ++k, p *= u) a(r, k) = p;
    b.row(r++) = y.row(i);
  }
  fit.coeffs = a.householderQr().solve(b);
  return fit;
}

}  // namespace vizir
