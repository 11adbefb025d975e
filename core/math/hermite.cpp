#include "core/math/hermite.hpp"

namespace vizir {

Hermite3d quinticHermite(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0,
                         const Eigen::Vector3d& a0, const Eigen::Vector3d& p1,
                         const Eigen::Vector3d& v1, const Eigen::Vector3d& a1, double h,
                         double s) {
  // p(u) = sum c_k u^k, u = s/h in [0, 1]; derivative data scaled by h, h^2. The basis of
  // quinticHermiteCoefficients (hermite.hpp) written out with c5's -3 V0 - 3 V1 expanded: the
  // ephemerides' rounding, kept so that every output stays byte for byte what it was (the
  // template's -3 (V0 + V1) moves the last bits of every attitude downstream).
  const Eigen::Vector3d P0 = p0, P1 = p1, V0 = v0 * h, V1 = v1 * h, A0 = a0 * (h * h),
                        A1 = a1 * (h * h);
  const Eigen::Vector3d c0 = P0, c1 = V0, c2 = 0.5 * A0;
  const Eigen::Vector3d c3 = 10.0 * (P1 - P0) - 6.0 * V0 - 4.0 * V1 - 1.5 * A0 + 0.5 * A1;
  const Eigen::Vector3d c4 = -15.0 * (P1 - P0) + 8.0 * V0 + 7.0 * V1 + 1.5 * A0 - A1;
  const Eigen::Vector3d c5 = 6.0 * (P1 - P0) - 3.0 * V0 - 3.0 * V1 - 0.5 * A0 + 0.5 * A1;
  const double u = s / h;
  Hermite3d out;
  out.p = c0 + u * (c1 + u * (c2 + u * (c3 + u * (c4 + u * c5))));
  out.dp = (c1 + u * (2.0 * c2 + u * (3.0 * c3 + u * (4.0 * c4 + u * 5.0 * c5)))) / h;
  out.ddp = (2.0 * c2 + u * (6.0 * c3 + u * (12.0 * c4 + u * 20.0 * c5))) / (h * h);
  return out;
}

Hermite3d cubicHermite(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0,
                       const Eigen::Vector3d& p1, const Eigen::Vector3d& v1, double h, double s) {
  const Eigen::Vector3d V0 = v0 * h, V1 = v1 * h;
  const Eigen::Vector3d c0 = p0, c1 = V0;
  const Eigen::Vector3d c2 = 3.0 * (p1 - p0) - 2.0 * V0 - V1;
  const Eigen::Vector3d c3 = -2.0 * (p1 - p0) + V0 + V1;
  const double u = s / h;
  Hermite3d out;
  out.p = c0 + u * (c1 + u * (c2 + u * c3));
  out.dp = (c1 + u * (2.0 * c2 + u * 3.0 * c3)) / h;
  out.ddp = (2.0 * c2 + u * 6.0 * c3) / (h * h);
  return out;
}

}  // namespace vizir
