#include "core/route/route_curvature.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/earth/constants.hpp"
#include "core/earth/ellipsoid_normal.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

Eigen::Vector3d normalAt(const Ellipsoid& earth, const Eigen::Vector3d& p) {
  const Geodetic g = earth.toGeodetic(p);
  return ellipsoidNormalEcef(g.lat_rad, g.lon_rad);
}

}  // namespace

double geodesicCurvature_1_m(const RouteCurve& curve, const Ellipsoid& earth, double s_m) {
  const double d = 25.0, L = curve.length_m();
  const double a = std::clamp(s_m - d, 0.0, L), b = std::clamp(s_m + d, 0.0, L);
  const Eigen::Vector3d T = curve.tangent_ecef(s_m).normalized();
  const Eigen::Vector3d dT =
      (curve.tangent_ecef(b).normalized() - curve.tangent_ecef(a).normalized()) / (b - a);
  return dT.dot(normalAt(earth, curve.point_ecef_m(s_m)).cross(T));
}

CurvatureReport routeCurvature(const RouteCurve& curve, const Ellipsoid& earth, double step_m) {
  CurvatureReport r;
  const double L = curve.length_m();
  const int n = std::max(2, static_cast<int>(std::ceil(L / step_m)));
  for (int i = 0; i <= n; ++i) {
    const double s = L * i / n;
    const double k = std::abs(geodesicCurvature_1_m(curve, earth, s));
    if (k > r.max_curvature_1_m || i == 0) {
      r.max_curvature_1_m = k;
      r.at_arc_length_m = s;
    }
  }
  r.at = earth.toGeodetic(curve.point_ecef_m(r.at_arc_length_m));
  return r;
}

CurvatureReport checkRouteCurvature(const RouteCurve& curve, const Ellipsoid& earth,
                                    double limit_1_m, double step_m) {
  const double L = curve.length_m();
  const int n = std::max(2, static_cast<int>(std::ceil(L / step_m)));
  for (int i = 0; i <= n; ++i) {
    const double s = L * i / n;
    const double k = std::abs(geodesicCurvature_1_m(curve, earth, s));
    if (k > limit_1_m) {
      const Geodetic g = earth.toGeodetic(curve.point_ecef_m(s));
      std::ostringstream msg;
      msg << "the route's curvature " << k << " 1/m at lat " << g.lat_rad * kRadToDeg << " deg, lon "
          << g.lon_rad * kRadToDeg << " deg (arc length " << s << " m) exceeds the limit "
          << limit_1_m << " 1/m the actuators allow (000 eq 12)";
      throw NoSolutionError(msg.str());
    }
  }
  return routeCurvature(curve, earth, step_m);
}

}  // namespace vizir
