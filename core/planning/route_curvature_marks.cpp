#include "core/planning/route_curvature_marks.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "core/control/error_bounds.hpp"
#include "core/earth/ellipsoid.hpp"
#include "core/route/route_curvature.hpp"
#include "core/route/spline_route.hpp"
#include "core/util/errors.hpp"

namespace vizir {

bool RouteCurvatureMarks::anyBeyond() const {
  return std::any_of(spans.begin(), spans.end(), [](const CurvatureSpan& s) { return s.beyond; });
}

int RouteCurvatureMarks::worstSpan() const {
  int w = -1;
  for (int i = 0; i < static_cast<int>(spans.size()); ++i)
    if (w < 0 || spans[i].max_curvature_1_m > spans[w].max_curvature_1_m) w = i;
  return w;
}

namespace {

std::optional<double> rangeEstimate_m(const Mission& m, const RouteSpec& spec, const Eigen::Vector3d& start_ecef_m,
                                      const GuidanceEnvironment* env, double t0_s, double t1_s) {
  if (env && spec.start_s >= t0_s && spec.start_s <= t1_s)
    return curvatureRange_m(env->at(spec.start_s).ecef.r_m, start_ecef_m);
  switch (m.orbit.kind) {
    case OrbitKind::Circular:
    case OrbitKind::SunSynchronous: return m.orbit.altitude_km * 1e3 - spec.height_m;
    case OrbitKind::Keplerian:
      return m.orbit.a_km * 1e3 - Ellipsoid::fromKind(m.ellipsoid).a_m() - spec.height_m;
    case OrbitKind::Tle:
    case OrbitKind::Ephemeris: return std::nullopt;  // no altitude without the ephemeris
  }
  return std::nullopt;
}

}  // namespace

std::optional<RouteCurvatureMarks> routeCurvatureMarks(const Mission& m, const RouteSpec& spec,
                                                       const std::vector<LatLonDeg>& points,
                                                       const GuidanceEnvironment* env, double t0_s,
                                                       double t1_s) {
  if (spec.kind != RouteKind::Curve || points.size() < 3) return std::nullopt;
  const Ellipsoid earth = Ellipsoid::fromKind(m.ellipsoid);  // the spline keeps a reference
  std::shared_ptr<SplineRoute> curve;
  try {
    curve = SplineRoute::fromDegrees(earth, points, spec.height_m);
  } catch (const InputError&) {
    return std::nullopt;  // points closer than 1 m: the validator reports it
  }
  const auto rho = rangeEstimate_m(m, spec, curve->point_ecef_m(0.0), env, t0_s, t1_s);
  if (!rho || !(*rho > 0.0)) return std::nullopt;
  Eigen::Matrix3d J;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) J(i, j) = m.spacecraft.inertia_kg_m2[i][j];
  RouteCurvatureMarks marks;
  marks.range_m = *rho;
  marks.limit_1_m = routeCurvatureLimit_1_m(m.camera.focal_length_m, m.camera.image_speed_mm_s * 1e-3, *rho,
                                            m.spacecraft.max_torque_N_m, J);
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    const double s0 = curve->arcLengthOfPoint(i), s1 = curve->arcLengthOfPoint(i + 1);
    CurvatureSpan span;
    for (int k = 0; k <= kCurvatureSamplesPerSpan; ++k) {
      const double s = s0 + (s1 - s0) * k / kCurvatureSamplesPerSpan;
      span.max_curvature_1_m = std::max(span.max_curvature_1_m, std::abs(geodesicCurvature_1_m(*curve, earth, s)));
    }
    span.beyond = span.max_curvature_1_m > marks.limit_1_m;
    for (int k = 0; k <= kSplinePathSamples; ++k) {
      const Geodetic g = earth.toGeodetic(curve->point_ecef_m(s0 + (s1 - s0) * k / kSplinePathSamples));
      span.path_deg.push_back({g.lat_rad * 180.0 / M_PI, g.lon_rad * 180.0 / M_PI});
    }
    marks.spans.push_back(span);
  }
  return marks;
}

}  // namespace vizir
