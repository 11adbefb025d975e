#include "core/earth/ray_ellipsoid.hpp"

#include <cmath>

#include "core/util/errors.hpp"

namespace vizir {

RayIntersection intersectRay(const Ellipsoid& earth, const Eigen::Vector3d& o,
                             const Eigen::Vector3d& d, double height_m) {
  const double dn = d.norm();
  if (!(dn > 0.0) || !std::isfinite(dn)) throw InputError("the line of sight has no direction (the attitude is not finite)");
  const double a = earth.a_m() + height_m, b = earth.b_m() + height_m;
  if (!(b > 0.0)) throw InputError("the route height puts the ground below the Earth's centre");
  const Eigen::Vector3d scale(1.0 / a, 1.0 / a, 1.0 / b);
  const Eigen::Vector3d os = o.cwiseProduct(scale);
  const Eigen::Vector3d du = d / dn;                  // unit direction in ECEF: l is the range
  const Eigen::Vector3d ds = du.cwiseProduct(scale);  // scaled direction
  const double A = ds.squaredNorm();
  const double half_b = os.dot(ds);                   // B / 2
  const double C = os.squaredNorm() - 1.0;
  if (C <= 0.0) throw NoSolutionError("ray: origin on or inside the ellipsoid");
  // disc/(4A) in unit-sphere units = 1 - dist'^2 (see header); computed stably.
  const Eigen::Vector3d dsu = ds / std::sqrt(A);
  const Eigen::Vector3d perp = os - os.dot(dsu) * dsu;  // closest approach of the line
  const double q = 1.0 - perp.squaredNorm();
  RayIntersection out;
  if (half_b >= 0.0) return out;  // pointing away (the origin is outside): no root ahead
  if (q < -kHorizonTolerance) return out;
  double l;
  if (q <= kHorizonTolerance) {
    out.hit = RayHit::Horizon;
    l = -half_b / A;
  } else {
    out.hit = RayHit::Hit;
    // Nearer root, in the cancellation-free form l = C / (-B/2 + sqrt(disc)/2).
    const double sq = std::sqrt(q * A);  // sqrt(disc)/2 = sqrt(A q), since disc/4 = A q
    l = C / (-half_b + sq);
  }
  out.range_m = l;
  out.point_ecef_m = o + l * du;
  return out;
}

}  // namespace vizir
