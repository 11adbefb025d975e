// Every guidance law of the demo mission, checked from the outside: the image motion measured
// by re-projecting fixed ground points between neighbouring times (independent of the IMV
// model) equals the model's and meets the law's conditions; the published CSV is consistent
// with itself (v = dr/dt, w = the attitude's rate, eps = dw/dt).
#include <gtest/gtest.h>

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/GeodesicLine.hpp>
#include <cstdlib>
#include <memory>
#include <sstream>

#include "core/earth/constants.hpp"
#include "core/earth/ray_ellipsoid.hpp"
#include "core/guidance/guidance_csv.hpp"
#include "core/guidance/guidance_plan.hpp"
#include "core/imaging/sight.hpp"
#include "core/math/quaternion_kinematics.hpp"
#include "core/mission/mission_json.hpp"

namespace vizir {
namespace {

const GuidancePlan& demoPlan() {
  static const std::shared_ptr<const GuidancePlan> plan =
      GuidancePlan::compute(loadMission(std::string(VIZIR_SOURCE_DIR) + "/resources/missions/demo.json"));
  return *plan;
}

// Image of a fixed ground point at time t, from the published position and attitude only.
FocalPoint imageOf(const GuidancePlan& plan, const RouteGuidance& route, const Eigen::Vector3d& m,
                   double t) {
  const GuidanceSample s = plan.sample(route, t);
  return projectToFocalPlane(s.q_cam_from_ecef.toRotationMatrix() * (m - s.ecef.r_m),
                             plan.environment().camera().focal_length_m);
}

struct Measured {
  ImageVelocity centre, left, right;  // residuals against (V*, 0), m/s
};

Measured reprojected(const GuidancePlan& plan, const RouteGuidance& route, double t) {
  const GuidanceSample s = plan.sample(route, t);
  const Camera& cam = plan.environment().camera();
  const DetectorArray& arr = cam.arrays[route.reference_array];
  const CameraPose pose{s.ecef.r_m, s.ecef.v_m_s, s.q_cam_from_ecef.toRotationMatrix()};
  auto measure = [&](const FocalPoint& fp) {
    const auto sight = sightAt(plan.environment().ellipsoid(), pose, fp, cam.focal_length_m,
                               route.height_m);
    EXPECT_TRUE(sight.has_value());
    const double h = 0.01;
    const FocalPoint a = imageOf(plan, route, sight->point_ecef_m, t - h);
    const FocalPoint b = imageOf(plan, route, sight->point_ecef_m, t + h);
    return ImageVelocity{(b.x_m - a.x_m) / (2 * h) - cam.image_speed_m_s, (b.z_m - a.z_m) / (2 * h)};
  };
  return {measure(arr.centre), measure(arr.left()), measure(arr.right())};
}

constexpr double kMmS = 1e-3;

}  // namespace

TEST(DemoLaws, ReprojectedImageMotionEqualsTheModelAndMeetsEachLawsConditions) {
  const GuidancePlan& plan = demoPlan();
  ASSERT_EQ(plan.routes().size(), 5u);  // three routes joined by two slews
  double worst_model_gap = 0, worst_align_edge = 0;
  for (const RouteGuidance& route : plan.routes()) {
    if (route.route_index < 0) continue;  // slews: no imaging condition
    for (double t = route.t0_s + 0.05; t < route.t1_s - 0.05; t += 3.7) {
      const Measured m = reprojected(plan, route, t);
      const GuidanceSample s = plan.sample(route, t);
      // The model (the published residual columns) agrees with the measurement.
      for (auto [meas, model] : {std::pair{m.centre, s.residual_centre}, {m.left, s.residual_left},
                                 {m.right, s.residual_right}}) {
        worst_model_gap = std::max({worst_model_gap, std::abs(meas.vx_m_s - model.vx_m_s),
                                    std::abs(meas.vz_m_s - model.vz_m_s)});
      }
      // Every law: no transverse image motion at the reference array's centre.
      EXPECT_LT(std::abs(m.centre.vz_m_s), 0.005 * kMmS) << "route " << route.route_index << " t " << t;
      if (route.route_index == 0) {  // alignment: V* at both edges (002 eq 4.5)
        worst_align_edge = std::max({worst_align_edge, std::abs(m.left.vx_m_s), std::abs(m.right.vx_m_s)});
      } else if (route.route_index == 1) {  // route following: V* at the centre (000 eq 2)
        EXPECT_LT(std::abs(m.centre.vx_m_s), 0.005 * kMmS) << "t " << t;
      }
    }
  }
  EXPECT_LT(worst_model_gap, 1e-4 * kMmS);  // measured 2e-5 mm/s
  EXPECT_LT(worst_align_edge, 0.001 * kMmS);  // measured 1.4e-5; the seed asks 0.05 (fig 5.1)
  std::printf("reprojection vs model: %.3g mm/s; alignment edges vs V*: %.3g mm/s\n",
              worst_model_gap / kMmS, worst_align_edge / kMmS);
}

TEST(DemoLaws, ZeroPitchHoldsPitchZeroAndRollConstant) {
  const GuidancePlan& plan = demoPlan();
  const RouteGuidance& route = plan.routes()[4];
  ASSERT_EQ(route.route_index, 2);
  for (double t = route.t0_s; t <= route.t1_s; t += 5.0) {
    const GuidanceSample s = plan.sample(route, t);
    EXPECT_NEAR(s.angles.pitch_rad * kRadToDeg, 0.0, 1e-8);
    EXPECT_NEAR(s.angles.roll_rad * kRadToDeg, 10.0, 1e-8);
  }
}

TEST(DemoLaws, RouteFollowingBoresightTraceStaysOnTheGeodesic) {
  const GuidancePlan& plan = demoPlan();
  const RouteGuidance& route = plan.routes()[2];
  ASSERT_EQ(route.route_index, 1);
  const Ellipsoid& earth = plan.environment().ellipsoid();
  const GeographicLib::Geodesic g(earth.a_m(), earth.f());
  const GeographicLib::GeodesicLine line = g.InverseLine(43.5, 8.4, 47.4, 7.3);
  double worst = 0.0;
  for (double t = route.t0_s; t <= route.t1_s; t += 2.0) {
    const GuidanceSample s = plan.sample(route, t);
    const Eigen::Vector3d bore = s.q_cam_from_ecef.toRotationMatrix().row(2).transpose();
    const RayIntersection hit = intersectRay(earth, s.ecef.r_m, bore);
    ASSERT_EQ(hit.hit, RayHit::Hit);
    // Distance from the trace point to the geodesic: golden-section search along the line.
    auto dist = [&](double s12) {
      double lat, lon;
      line.Position(s12, lat, lon);
      return (earth.toEcef_m({lat * kDegToRad, lon * kDegToRad, 0.0}) - hit.point_ecef_m).norm();
    };
    double lo = 0, hi = line.Distance();
    for (int i = 0; i < 200; ++i) {
      const double a = lo + 0.382 * (hi - lo), b = lo + 0.618 * (hi - lo);
      (dist(a) < dist(b) ? hi : lo) = dist(a) < dist(b) ? b : a;
    }
    worst = std::max(worst, dist(0.5 * (lo + hi)));
  }
  EXPECT_LT(worst, 1.0);  // metres; measured ~1e-6
  std::printf("boresight trace to geodesic: %.3g m\n", worst);
}

// The CSV as written: parse the text rows back and differentiate them.
TEST(DemoLaws, CsvIsConsistentWithItself) {
  const GuidancePlan& plan = demoPlan();
  const auto& cols = guidanceCsvColumns();
  auto col = [&](const std::string& name) {
    return static_cast<size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin());
  };
  for (const RouteGuidance& route : plan.routes()) {
    const double step = 0.01;
    std::vector<std::vector<double>> rows;
    for (double t : outputTimes(route.t0_s + 10.0, route.t0_s + 10.5, step)) {
      std::stringstream ss(guidanceCsvRow(plan.sample(route, t), plan.environment().camera()).text());
      std::vector<double> v;
      std::string field;
      while (std::getline(ss, field, ',')) v.push_back(std::strtod(field.c_str(), nullptr));
      rows.push_back(v);
    }
    ASSERT_EQ(rows[0].size(), cols.size());
    for (size_t i = 1; i + 1 < rows.size(); ++i) {
      const auto &a = rows[i - 1], &b = rows[i], &c = rows[i + 1];
      for (int k = 0; k < 3; ++k) {
        const size_t r = col("r_ecef_x_m") + k, v = col("v_ecef_x_m_s") + k;
        EXPECT_NEAR((c[r] - a[r]) / (2 * step), b[v], 2e-4);  // nominal Earth rate: ~3e-5 m/s
        const size_t w = col("w_cam_eci_x_rad_s") + k, e = col("eps_cam_eci_x_rad_s2") + k;
        EXPECT_NEAR((c[w] - a[w]) / (2 * step), b[e], 1e-9) << "route " << route.route_index << " t " << b[0] << " k " << k;
      }
      const size_t q = col("q_cam_from_eci_w");
      const Eigen::Vector4d qa(a[q], a[q + 1], a[q + 2], a[q + 3]), qb(b[q], b[q + 1], b[q + 2], b[q + 3]),
          qc(c[q], c[q + 1], c[q + 2], c[q + 3]);
      ASSERT_GT(qa.dot(qc), 0.0);  // sign continuity
      const Eigen::Vector3d w_num = angularVelocityFromQuatRate(qb, (qc - qa) / (2 * step));
      const size_t w = col("w_cam_eci_x_rad_s");
      EXPECT_LT((w_num - Eigen::Vector3d(b[w], b[w + 1], b[w + 2])).norm(), 1e-9);
    }
  }
}

}  // namespace vizir
