#include "core/planning/ground_geometry.hpp"

#include <algorithm>
#include <cmath>

#include "core/imaging/sight.hpp"
#include "core/math/angles.hpp"

namespace vizir {
namespace {

GeoTimePoint toPoint(const Ellipsoid& e, double t, const Eigen::Vector3d& r_ecef_m) {
  const Geodetic g = e.toGeodetic(r_ecef_m);
  return {t, g.lat_rad * kRadToDeg, g.lon_rad * kRadToDeg};
}

CameraPose poseOf(const GuidanceSample& s) {
  return CameraPose{s.ecef.r_m, s.ecef.v_m_s, s.q_cam_from_ecef.toRotationMatrix(),
                    s.w_cam_ecef_rad_s};
}

std::vector<double> times(double t0, double t1, double step) {
  std::vector<double> out;
  const int n = std::max(1, static_cast<int>(std::ceil((t1 - t0) / step)));
  for (int i = 0; i <= n; ++i) out.push_back(std::min(t1, t0 + i * step));
  return out;
}

}  // namespace

std::vector<GeoTimePoint> groundTrack(const GuidanceEnvironment& env, double t0_s, double t1_s,
                                      double step_s) {
  // Samples on whole multiples of the step (so time ticks fall on samples), plus both ends.
  std::vector<double> ts{t0_s};
  for (double t = std::floor(t0_s / step_s + 1.0) * step_s; t < t1_s; t += step_s) ts.push_back(t);
  ts.push_back(t1_s);
  std::vector<GeoTimePoint> out;
  for (double t : ts) {
    const SpacecraftSample sc = env.at(t);
    out.push_back(toPoint(env.ellipsoid(), t, sc.ecef.r_m));
  }
  return out;
}

RouteGround routeGround(const GuidancePlan& plan, const RouteGuidance& route, double step_s) {
  const GuidanceEnvironment& env = plan.environment();
  const Camera& cam = env.camera();
  RouteGround g;
  g.arrays.resize(cam.arrays.size());
  for (double t : times(route.t0_s, route.t1_s, step_s)) {
    const GuidanceSample s = plan.sample(route, t);
    g.trace.push_back({t, s.target.lat_rad * kRadToDeg, s.target.lon_rad * kRadToDeg});
    g.off_nadir_deg.push_back(s.off_nadir_rad * kRadToDeg);
    const CameraPose pose = poseOf(s);
    for (size_t a = 0; a < cam.arrays.size(); ++a) {
      const auto l = sightAt(env.ellipsoid(), pose, cam.arrays[a].left(), cam.focal_length_m,
                             route.height_m);
      const auto r = sightAt(env.ellipsoid(), pose, cam.arrays[a].right(), cam.focal_length_m,
                             route.height_m);
      if (!l || !r) continue;
      g.arrays[a].left.push_back(toPoint(env.ellipsoid(), t, l->point_ecef_m));
      g.arrays[a].right.push_back(toPoint(env.ellipsoid(), t, r->point_ecef_m));
    }
  }
  return g;
}

std::vector<std::vector<GeoTimePoint>> footprintAt(const GuidancePlan& plan,
                                                   const GuidanceSample& sample,
                                                   double height_m) {
  const GuidanceEnvironment& env = plan.environment();
  const Camera& cam = env.camera();
  const CameraPose pose = poseOf(sample);
  std::vector<std::vector<GeoTimePoint>> out;
  for (const DetectorArray& arr : cam.arrays) {
    std::vector<GeoTimePoint> pts;
    for (const FocalPoint& fp : {arr.left(), arr.centre, arr.right()}) {
      const auto hit = sightAt(env.ellipsoid(), pose, fp, cam.focal_length_m, height_m);
      if (hit) pts.push_back(toPoint(env.ellipsoid(), sample.t_s, hit->point_ecef_m));
    }
    out.push_back(std::move(pts));
  }
  return out;
}

}  // namespace vizir
