#include "core/route/seed000_curve.hpp"

#include <algorithm>
#include <cmath>

#include "core/earth/constants.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

constexpr int kPanels = 4000;
// 5-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr double kGlX[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                            0.9061798459386640};
constexpr double kGlW[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                            0.4786286704993665, 0.2369268850561891};

}  // namespace

Seed000Curve::Seed000Curve(const Ellipsoid& earth, const Seed000CurveParams& params)
    : a_e_(earth.a_m()), b_e_(earth.b_m()), c_(params) {
  if (!(c_.k > 0.0) || !(c_.p0 > 0.0) || !(c_.p1 > c_.p0) || !(c_.p1 < kPi / c_.k))
    throw InputError("seed 000 curve: need k > 0 and 0 < p0 < p1 < pi/k");
  p_nodes_.resize(kPanels + 1);
  s_nodes_.resize(kPanels + 1);
  p_nodes_[0] = c_.p0;
  s_nodes_[0] = 0.0;
  for (int i = 1; i <= kPanels; ++i) {
    p_nodes_[i] = c_.p0 + (c_.p1 - c_.p0) * i / kPanels;
    s_nodes_[i] = s_nodes_[i - 1] + arcLengthBetween(p_nodes_[i - 1], p_nodes_[i]);
  }
}

Eigen::Vector3d Seed000Curve::pointAtParameter(double p) const {
  const double phi = kPi / 2 - c_.k * p;
  const double lambda = c_.a * std::sin(c_.l * p) / std::sin(c_.k * p);
  const double cp = std::cos(phi), sp = std::sin(phi);
  const double h = 1.0 / std::sqrt(cp * cp / (a_e_ * a_e_) + sp * sp / (b_e_ * b_e_));
  return h * Eigen::Vector3d(std::cos(lambda) * cp, std::sin(lambda) * cp, sp);
}

Eigen::Vector3d Seed000Curve::derivativeAtParameter(double p) const {
  const double phi = kPi / 2 - c_.k * p;
  const double skp = std::sin(c_.k * p), ckp = std::cos(c_.k * p);
  const double slp = std::sin(c_.l * p), clp = std::cos(c_.l * p);
  const double lambda = c_.a * slp / skp;
  const double dphi = -c_.k;
  const double dlambda = c_.a * (c_.l * clp * skp - c_.k * slp * ckp) / (skp * skp);
  const double cp = std::cos(phi), sp = std::sin(phi), cl = std::cos(lambda), sl = std::sin(lambda);
  const double q = cp * cp / (a_e_ * a_e_) + sp * sp / (b_e_ * b_e_);
  const double h = 1.0 / std::sqrt(q);
  // dh/dphi = -1/2 q^(-3/2) dq/dphi, dq/dphi = 2 sin cos (1/b^2 - 1/a^2).
  const double dh = -h * h * h * sp * cp * (1.0 / (b_e_ * b_e_) - 1.0 / (a_e_ * a_e_));
  const Eigen::Vector3d u(cl * cp, sl * cp, sp);
  const Eigen::Vector3d du_dphi(-cl * sp, -sl * sp, cp);
  const Eigen::Vector3d du_dlambda(-sl * cp, cl * cp, 0.0);
  return dh * dphi * u + h * (dphi * du_dphi + dlambda * du_dlambda);
}

double Seed000Curve::arcLengthBetween(double pa, double pb) const {
  const double mid = 0.5 * (pa + pb), half = 0.5 * (pb - pa);
  double sum = 0.0;
  for (int i = 0; i < 5; ++i) sum += kGlW[i] * derivativeAtParameter(mid + half * kGlX[i]).norm();
  return half * sum;
}

double Seed000Curve::parameterAt(double s_m) const {
  const double s = s_m;
  const auto it = std::upper_bound(s_nodes_.begin(), s_nodes_.end(), s);
  const size_t i = std::min<size_t>(std::max<long>(it - s_nodes_.begin() - 1, 0), kPanels - 1);
  const double pa = p_nodes_[i];
  double p = pa + (p_nodes_[i + 1] - pa) * (s - s_nodes_[i]) / (s_nodes_[i + 1] - s_nodes_[i]);
  for (int iter = 0; iter < 4; ++iter) {
    const double f = s_nodes_[i] + arcLengthBetween(pa, p) - s;
    p -= f / derivativeAtParameter(p).norm();
  }
  return p;
}

Eigen::Vector3d Seed000Curve::point_ecef_m(double s_m) const { return pointAtParameter(parameterAt(s_m)); }

Eigen::Vector3d Seed000Curve::tangent_ecef(double s_m) const {
  return derivativeAtParameter(parameterAt(s_m)).normalized();
}

}  // namespace vizir
