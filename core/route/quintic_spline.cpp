#include "core/route/quintic_spline.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/math/hermite.hpp"

namespace vizir {
namespace {

// Quintic Hermite coefficients in s in [0, 1] from values, first and second derivatives (in u,
// scaled here by h and h^2).
std::array<double, 6> hermite(double p0, double m0, double M0, double p1, double m1, double M1,
                              double h) {
  return quinticHermiteCoefficients(p0, h * m0, h * h * M0, p1, h * m1, h * h * M1);
}

// Third and fourth derivatives (in u) of the interval polynomial at s = 0 and s = 1.
Eigen::Vector4d endDerivatives(const std::array<double, 6>& c, double h) {
  const double h3 = h * h * h, h4 = h3 * h;
  return {6.0 * c[3] / h3, (6.0 * c[3] + 24.0 * c[4] + 60.0 * c[5]) / h3, 24.0 * c[4] / h4,
          (24.0 * c[4] + 120.0 * c[5]) / h4};
}

}  // namespace

QuinticSpline::QuinticSpline(const std::vector<double>& knots,
                             const std::vector<Eigen::Vector3d>& points)
    : u_(knots) {
  const size_t n = knots.size();
  if (n < 3 || points.size() != n) throw std::invalid_argument("QuinticSpline: 3 points or more");
  for (size_t i = 1; i < n; ++i)
    if (!(knots[i] > knots[i - 1])) throw std::invalid_argument("QuinticSpline: knots increase");
  // Unknowns x = (m_0, M_0, ..., m_n, M_n) per coordinate. The conditions are linear in x and
  // in the points: residual(x) = A x + r0, A's columns found by unit evaluations.
  auto residual = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& p) {
    Eigen::VectorXd r(2 * n);
    std::vector<Eigen::Vector4d> d(n - 1);
    for (size_t i = 0; i + 1 < n; ++i)
      d[i] = endDerivatives(hermite(p[i], x[2 * i], x[2 * i + 1], p[i + 1], x[2 * i + 2],
                                    x[2 * i + 3], u_[i + 1] - u_[i]),
                            u_[i + 1] - u_[i]);
    r[0] = d[0][0];          // p''' = 0 at the start
    r[1] = d[0][2];          // p'''' = 0 at the start
    r[2 * n - 2] = d[n - 2][1];
    r[2 * n - 1] = d[n - 2][3];
    for (size_t i = 1; i + 1 < n; ++i) {
      r[2 * i] = d[i - 1][1] - d[i][0];      // p''' continuous
      r[2 * i + 1] = d[i - 1][3] - d[i][2];  // p'''' continuous
    }
    return r;
  };
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2 * n);
  Eigen::MatrixXd A(2 * n, 2 * n);
  for (size_t j = 0; j < 2 * n; ++j) A.col(j) = residual(Eigen::VectorXd::Unit(2 * n, j), Eigen::VectorXd::Zero(n));
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
  std::vector<Eigen::VectorXd> x(3);
  std::vector<Eigen::VectorXd> p(3, Eigen::VectorXd(n));
  for (int k = 0; k < 3; ++k) {
    for (size_t i = 0; i < n; ++i) p[k][i] = points[i][k];
    x[k] = lu.solve(-residual(zero, p[k]));
  }
  for (size_t i = 0; i + 1 < n; ++i) {
    std::array<Eigen::Vector3d, 6> c;
    for (int k = 0; k < 3; ++k) {
      const std::array<double, 6> ck = hermite(p[k][i], x[k][2 * i], x[k][2 * i + 1], p[k][i + 1],
                                               x[k][2 * i + 2], x[k][2 * i + 3], u_[i + 1] - u_[i]);
      for (int j = 0; j < 6; ++j) c[j][k] = ck[j];
    }
    c_.push_back(c);
  }
}

size_t QuinticSpline::interval(double u) const {
  const size_t i = std::upper_bound(u_.begin(), u_.end(), u) - u_.begin();
  return std::min(std::max<size_t>(i, 1), u_.size() - 1) - 1;
}

Eigen::Vector3d QuinticSpline::value(double u) const { return derivative(u, 0); }

Eigen::Vector3d QuinticSpline::derivative(double u, int order) const {
  const size_t i = interval(u);
  const double h = u_[i + 1] - u_[i], s = (u - u_[i]) / h;
  // d^order/ds^order of sum c_k s^k, then / h^order.
  const Eigen::Vector3d out = quinticDerivativeInU(c_[i], s, order);
  return out / std::pow(h, order);
}

}  // namespace vizir
