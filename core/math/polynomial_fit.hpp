// Least-squares polynomial fit of a vector function of time (m columns) on one segment, on the
// normalised time u = (t - t_mid) / half_span in [-1, 1] (keeps the degree-7 Vandermonde matrix
// well conditioned), solved by Householder QR.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace vizir {

struct PolynomialFit {
  double t_mid_s = 0.0, half_span_s = 1.0;
  Eigen::MatrixXd coeffs;  ///< (degree + 1) x m, coefficient of u^k in row k

  Eigen::VectorXd value(double t_s) const;
  void value(double t_s, Eigen::VectorXd& out) const;  ///< into out (no allocation once sized)
  Eigen::VectorXd derivative(double t_s) const;  ///< d/dt, per second
};

/// Fits rows y.row(i) at times t[i] for the rows with use[i] != 0. Needs more used rows than
/// the degree (else the degree drops to what the rows allow).
PolynomialFit fitPolynomial(const std::vector<double>& t_s, const Eigen::MatrixXd& y,
                            const std::vector<char>& use, int degree);

}  // namespace vizir
