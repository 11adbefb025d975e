// One definition of smear (core/imaging/image_quality.hpp): the camera's line rate
// is the guidance's (each zone's charge moves at the longitudinal IMV the GUIDANCE gives at the
// zone's centre), the image moves as the ACTUAL attitude makes it, and the smear is the residual
// over the TDI accumulation time m T, T = d / V_line (002 §1.2, eq 1.1). guidance.csv and
// sim.csv/summary.json use it both: a loop that tracks perfectly has the guidance's smear, and a
// known attitude error gives the smear re-measured here independently, by re-projecting ground
// points (no IMV formula).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/frames/eci_ecef.hpp"
#include "core/mission/mission_json.hpp"
#include "core/simulation/plan_reference.hpp"
#include "core/simulation/route_simulation.hpp"

namespace vizir {
namespace {

struct Demo {
  Mission mission;
  std::shared_ptr<const GuidancePlan> plan;
  explicit Demo(int zones) : mission(loadMission(std::string(VIZIR_SOURCE_DIR) + "/resources/missions/demo.json")) {
    for (DetectorArraySpec& a : mission.camera.arrays) a.zones = zones;
    mission.routes = {mission.routes[2]};  // the zero-pitch track: V* not held at the centre
    plan = GuidancePlan::compute(mission);
  }
  const RouteGuidance& route() const { return plan->routes().front(); }
};

// A closed-loop sample whose camera has the attitude q_cam_from_eci and rate w_cam_eci (camera
// axes), through the mission's mount.
ClosedLoopSample cameraAt(const Mission& m, double t_s, const Eigen::Quaterniond& q_cam_from_eci,
                          const Eigen::Vector3d& w_cam_eci_rad_s) {
  const Eigen::Quaterniond mount = cameraFromBody(m.camera);
  ClosedLoopSample s;
  s.t_s = t_s;
  s.q_body_from_eci = (mount.conjugate() * q_cam_from_eci).normalized();
  s.w_body_eci_rad_s = mount.conjugate() * w_cam_eci_rad_s;
  return s;
}

// Independent re-measurement: the ground point seen at a focal point (ray and WGS-84 ellipsoid,
// solved here), re-projected at t -+ h with the camera moved along v and turned at w (relative
// to ECEF, camera axes); central differences give its image velocity.
struct Reprojection {
  Eigen::Vector3d r_ecef_m, v_ecef_m_s, w_cam_ecef_rad_s;
  Eigen::Matrix3d R_cam_from_ecef;
  double f_m = 0.0;

  Eigen::Vector3d ground(const FocalPoint& fp) const {
    const Eigen::Vector3d d = R_cam_from_ecef.transpose() * Eigen::Vector3d(-fp.x_m / f_m, -fp.z_m / f_m, 1.0).normalized();
    const double a = 6378137.0, b = a * (1.0 - 1.0 / 298.257223563);
    const Eigen::Vector3d s(1.0 / a, 1.0 / a, 1.0 / b);
    const Eigen::Vector3d p = r_ecef_m.cwiseProduct(s), q = d.cwiseProduct(s);
    const double A = q.squaredNorm(), B = 2.0 * p.dot(q), C = p.squaredNorm() - 1.0;
    const double l = (-B - std::sqrt(B * B - 4.0 * A * C)) / (2.0 * A);
    return r_ecef_m + l * d;
  }
  ImageVelocity velocity(const FocalPoint& fp) const {
    const Eigen::Vector3d P = ground(fp);
    auto focal = [&](double h) {
      const Eigen::Matrix3d turn = Eigen::AngleAxisd(-w_cam_ecef_rad_s.norm() * h, w_cam_ecef_rad_s.normalized()).toRotationMatrix();
      const Eigen::Vector3d p = turn * R_cam_from_ecef * (P - (r_ecef_m + v_ecef_m_s * h));
      return Eigen::Vector2d(-f_m * p.x() / p.z(), -f_m * p.y() / p.z());
    };
    const double h = 1e-3;
    const Eigen::Vector2d v = (focal(h) - focal(-h)) / (2.0 * h);
    return {v.x(), v.y()};
  }
};

Reprojection reprojection(const GuidancePlan& plan, double t_s, const Eigen::Quaterniond& q_cam_from_eci,
                          const Eigen::Vector3d& w_cam_eci_rad_s) {
  const SpacecraftSample sc = plan.environment().at(t_s);
  Reprojection r;
  r.r_ecef_m = sc.ecef.r_m;
  r.v_ecef_m_s = sc.ecef.v_m_s;
  r.R_cam_from_ecef = q_cam_from_eci.toRotationMatrix() * sc.R_ecef_from_eci.transpose();
  r.w_cam_ecef_rad_s = w_cam_eci_rad_s - r.R_cam_from_ecef * Eigen::Vector3d(0, 0, 7.2921158553e-5);
  r.f_m = plan.environment().camera().focal_length_m;
  return r;
}

// Smear over every array and zone (002 §1.2): line speed Vx at the zone's centre under the
// guidance, residuals of the actual image at the zone's centre and edges, times m / V_line.
double independentSmear_px(const Camera& cam, const Reprojection& guidance, const Reprojection& actual) {
  double worst_px = 0.0;
  for (const DetectorArray& a : cam.arrays)
    for (int k = 0; k < a.zones; ++k) {
      const double v_line = guidance.velocity(a.zoneCentre(k)).vx_m_s;
      const auto [l, r] = a.zoneEdges(k);
      for (const FocalPoint& fp : {a.zoneCentre(k), l, r}) {
        const ImageVelocity v = actual.velocity(fp);
        const double res = std::max(std::abs(v.vx_m_s - v_line), std::abs(v.vz_m_s));
        worst_px = std::max(worst_px, res * cam.tdi_stages / v_line);
      }
    }
  return worst_px;
}

TEST(SmearDefinition, APerfectlyTrackingCameraHasTheGuidanceSmearAndLineRate) {
  for (int zones : {1, 3}) {
    const Demo d(zones);
    const RouteGuidance& r = d.route();
    double max_px = 0.0;
    for (double t = r.t0_s; t <= r.t1_s; t += 10.0) {
      const GuidanceSample g = d.plan->sample(r, t);
      const SimRow row = simulatedRow(*d.plan, r, cameraFromBody(d.mission.camera),
                                      cameraAt(d.mission, t, g.q_cam_from_eci, g.w_cam_eci_rad_s));
      EXPECT_EQ(row.actual.line_rate_hz, g.line_rate_hz) << t;
      EXPECT_EQ(row.actual.line_speed_m_s, g.line_speed_m_s) << t;
      EXPECT_NEAR(row.actual.smear_max_px, g.smear_max_px, 1e-9 * g.smear_max_px) << t;
      // And both are the smear re-measured by re-projection.
      const Reprojection rp = reprojection(*d.plan, t, g.q_cam_from_eci, g.w_cam_eci_rad_s);
      EXPECT_NEAR(g.smear_max_px, independentSmear_px(d.plan->environment().camera(), rp, rp), 1e-6) << t;
      max_px = std::max(max_px, g.smear_max_px);
    }
    // The zero-pitch track's line rate follows the image: well inside 002 §1.2's 0.3-0.5 px
    // (a charge moving at V* would smear it by tens of pixels: the centre's Vx is not V*).
    std::printf("zero-pitch track, %d zone(s) an array: max smear %.4f px\n", zones, max_px);
    EXPECT_GT(max_px, 0.01);
    EXPECT_LT(max_px, 0.5);
  }
}

TEST(SmearDefinition, AKnownAttitudeErrorGivesTheSmearReMeasuredIndependently) {
  const Demo d(3);
  const RouteGuidance& r = d.route();
  const Camera& cam = d.plan->environment().camera();
  for (double t : {r.t0_s + 5.0, r.t0_s + 41.3, r.t1_s - 3.0}) {
    const GuidanceSample g = d.plan->sample(r, t);
    // 20 arcsec about the columns' axis, and 1e-5 rad/s (6e-5 m/s of image speed, 0.15 px) about
    // the rows' axis.
    const Eigen::Quaterniond err(Eigen::AngleAxisd(20.0 / 206265.0, Eigen::Vector3d::UnitX()));
    const Eigen::Quaterniond q = (err * g.q_cam_from_eci).normalized();
    const Eigen::Vector3d w = err * g.w_cam_eci_rad_s + Eigen::Vector3d(0.0, 1e-5, 0.0);
    const SimRow row = simulatedRow(*d.plan, r, cameraFromBody(d.mission.camera), cameraAt(d.mission, t, q, w));
    const double expected = independentSmear_px(cam, reprojection(*d.plan, t, g.q_cam_from_eci, g.w_cam_eci_rad_s),
                                                reprojection(*d.plan, t, q, w));
    std::printf("t = %.1f s: guidance smear %.4f px, with the error %.4f px (re-measured %.4f)\n", t,
                g.smear_max_px, row.actual.smear_max_px, expected);
    EXPECT_NEAR(row.actual.smear_max_px, expected, 1e-6) << t;
    EXPECT_GT(row.actual.smear_max_px, g.smear_max_px + 0.05) << t;  // the error shows
    EXPECT_EQ(row.actual.line_rate_hz, g.line_rate_hz) << t;         // the camera's rate is commanded
  }
}

TEST(SmearDefinition, TheClosedLoopKeepsTheGuidanceLineRateAndItsSmear) {
  const Demo d(1);
  const RouteGuidance& r = d.route();
  const RouteSimulation sim = simulateRoute(d.mission, *d.plan, r);
  ASSERT_GT(sim.rows.size(), 100u);
  double max_diff_px = 0.0, max_guidance_px = 0.0;
  for (const SimRow& row : sim.rows) {
    const GuidanceSample g = d.plan->sample(r, row.actual.t_s);
    ASSERT_EQ(row.actual.line_rate_hz, g.line_rate_hz) << row.actual.t_s;
    max_diff_px = std::max(max_diff_px, std::abs(row.actual.smear_max_px - g.smear_max_px));
    max_guidance_px = std::max(max_guidance_px, g.smear_max_px);
  }
  std::printf("closed loop, zero-pitch track: summary smear %.4f px, guidance %.4f px, worst "
              "difference at a row %.2e px\n", sim.figures.max_smear_px, max_guidance_px, max_diff_px);
  // From an aligned start the loop tracks to ~1e-6 rad: its smear is the guidance's.
  EXPECT_LT(max_diff_px, 2e-3);
  EXPECT_NEAR(sim.figures.max_smear_px, max_guidance_px, 2e-3);
}

}  // namespace
}  // namespace vizir
