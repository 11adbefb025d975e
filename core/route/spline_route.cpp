#include "core/route/spline_route.hpp"

#include <algorithm>
#include <cmath>

#include "core/earth/constants.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

std::vector<Eigen::Vector3d> ecefPoints(const Ellipsoid& earth, const std::vector<Geodetic>& pts,
                                        double height_m) {
  std::vector<Eigen::Vector3d> out;
  for (Geodetic g : pts) {
    g.h_m = height_m;
    out.push_back(earth.toEcef_m(g));
  }
  return out;
}

std::vector<double> chordKnots(const std::vector<Eigen::Vector3d>& p) {
  if (p.size() < 3) throw InputError("a curve route needs three points or more");
  std::vector<double> u{0.0};
  for (size_t i = 1; i < p.size(); ++i) {
    const double d = (p[i] - p[i - 1]).norm();
    if (!(d >= 1.0))
      throw InputError("points " + std::to_string(i - 1) + " and " + std::to_string(i) +
                       " of the curve are less than 1 m apart");
    u.push_back(u.back() + d);
  }
  return u;
}

// Gauss-Legendre, 5 points on [-1, 1].
constexpr double kGlX[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                            0.9061798459386640};
constexpr double kGlW[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                            0.4786286704993665, 0.2369268850561891};
constexpr double kPanel_m = 2000.0;

}  // namespace

SplineRoute::SplineRoute(const Ellipsoid& earth, const std::vector<Geodetic>& points,
                         double height_m)
    : earth_(earth),
      height_m_(height_m),
      knots_(chordKnots(ecefPoints(earth, points, height_m))),
      spline_(knots_, ecefPoints(earth, points, height_m)) {
  u_.push_back(0.0);
  s_.push_back(0.0);
  for (size_t i = 0; i + 1 < knots_.size(); ++i) {
    const double a = knots_[i], b = knots_[i + 1];
    const int panels = std::max(8, static_cast<int>(std::ceil((b - a) / kPanel_m)));
    for (int k = 1; k <= panels; ++k) {
      const double u = k == panels ? b : a + (b - a) * k / panels;
      s_.push_back(s_.back() + integrate(u_.back(), u));
      u_.push_back(u);
    }
  }
}

std::shared_ptr<SplineRoute> SplineRoute::fromDegrees(const Ellipsoid& earth,
                                                      const std::vector<LatLonDeg>& points,
                                                      double height_m) {
  std::vector<Geodetic> g;
  for (const LatLonDeg& p : points) g.push_back({p.lat_deg * kDegToRad, p.lon_deg * kDegToRad, 0.0});
  return std::make_shared<SplineRoute>(earth, g, height_m);
}

Eigen::Vector3d SplineRoute::project(const Eigen::Vector3d& x) const {
  Geodetic g = earth_.toGeodetic(x);
  g.h_m = height_m_;
  return earth_.toEcef_m(g);
}

Eigen::Vector3d SplineRoute::dr_du(double u) const {
  const Eigen::Vector3d x = spline_.value(u), dx = spline_.derivative(u, 1);
  const Geodetic g = earth_.toGeodetic(x);
  const double sl = std::sin(g.lat_rad), cl = std::cos(g.lat_rad);
  const double so = std::sin(g.lon_rad), co = std::cos(g.lon_rad);
  const Eigen::Vector3d e_lat(-sl * co, -sl * so, cl), e_lon(-so, co, 0.0);
  const double M = earth_.meridionalRadius_m(g.lat_rad), N = earth_.primeVerticalRadius_m(g.lat_rad);
  return (M + height_m_) / (M + g.h_m) * e_lat.dot(dx) * e_lat +
         (N + height_m_) / (N + g.h_m) * e_lon.dot(dx) * e_lon;
}

double SplineRoute::integrate(double u0, double u1) const {
  const double mid = 0.5 * (u0 + u1), half = 0.5 * (u1 - u0);
  double sum = 0.0;
  for (int i = 0; i < 5; ++i) sum += kGlW[i] * dr_du(mid + half * kGlX[i]).norm();
  return sum * half;
}

double SplineRoute::parameterAt(double s) const {
  size_t k = std::upper_bound(s_.begin(), s_.end(), s) - s_.begin();
  k = std::min(std::max<size_t>(k, 1), s_.size() - 1) - 1;
  double u = u_[k] + (u_[k + 1] - u_[k]) * (s - s_[k]) / (s_[k + 1] - s_[k]);
  for (int it = 0; it < 8; ++it) {
    const double g = s_[k] + integrate(u_[k], u) - s;
    u -= g / dr_du(u).norm();
    if (std::abs(g) < 1e-10) break;
  }
  return u;
}

Eigen::Vector3d SplineRoute::point_ecef_m(double s_m) const {
  return project(spline_.value(parameterAt(s_m)));
}

Eigen::Vector3d SplineRoute::tangent_ecef(double s_m) const {
  return dr_du(parameterAt(s_m)).normalized();
}

double SplineRoute::arcLengthOfPoint(size_t i) const {
  const auto it = std::lower_bound(u_.begin(), u_.end(), knots_.at(i) - 1e-9);
  return s_[it - u_.begin()];
}

}  // namespace vizir
