// A ground route's centre line: a smooth curve r(s) in ECEF parameterised by the arc length s
// of its trace on the ellipsoid (or of itself, for curves at a height).
#pragma once

#include <Eigen/Core>

namespace vizir {

class RouteCurve {
 public:
  virtual ~RouteCurve() = default;
  virtual double length_m() const = 0;
  /// The point at parameter s (clamped to [0, length] by implementations), ECEF, metres.
  virtual Eigen::Vector3d point_ecef_m(double s_m) const = 0;
  /// dr/ds (unit for a curve on the surface parameterised by its own arc length).
  virtual Eigen::Vector3d tangent_ecef(double s_m) const = 0;
  virtual double height_m() const = 0;
};

}  // namespace vizir
