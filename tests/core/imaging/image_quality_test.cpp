// Per-zone image quality (002 §1.2, §4.2): line rate matched at each zone's centre, residuals
// at its edges, smear over the TDI time, verdict.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "core/imaging/image_quality.hpp"

namespace vizir {
namespace {

struct Nadir {
  Ellipsoid earth = Ellipsoid::wgs84();
  Camera cam;
  CameraPose pose;
  explicit Nadir(int zones) {
    cam.arrays.push_back({"pan", {0.0, 0.0}, 0.0729, zones});
    const double r = 6378137.0 + 500e3;
    pose.r_ecef_m = {r, 0, 0};
    pose.v_ecef_m_s = {0, 7000.0, 1000.0};
    // Boresight to the centre of the Earth, +X along the velocity's main part.
    Eigen::Matrix3d R_ecef_from_cam;
    R_ecef_from_cam << Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(-1, 0, 0);
    pose.R_cam_from_ecef = R_ecef_from_cam.transpose();
    pose.w_cam_ecef_rad_s = {0.0, -7000.0 / 500e3 + cam.image_speed_m_s / cam.focal_length_m, 0.0};
  }
  /// The line speeds the pose itself commands (the guidance's own verdict).
  std::vector<double> matched() const { return commandedLineSpeeds(earth, cam, pose, 0.0); }
};

// The image velocity at a focal-plane point measured without the IMV model: the ground point
// under it (ray and WGS-84 ellipsoid solved here), re-projected (x = -f P_X / P_Z,
// z = -f P_Y / P_Z) from the camera moved by +-dt (r + v t, R(t) = exp(-[w]x t) R), central
// difference.
Eigen::Vector2d reprojectedVelocity(const Nadir& n, double x_m, double z_m) {
  const double f = n.cam.focal_length_m;
  const Eigen::Vector3d d = (n.pose.R_cam_from_ecef.transpose() * Eigen::Vector3d(-x_m / f, -z_m / f, 1.0)).normalized();
  const double a = 6378137.0, b = a * (1.0 - 1.0 / 298.257223563);
  const Eigen::Vector3d r = n.pose.r_ecef_m;
  const Eigen::Vector3d s(1 / (a * a), 1 / (a * a), 1 / (b * b));
  const double A = (d.array().square() * s.array()).sum(), B = 2 * (r.array() * d.array() * s.array()).sum(),
               C = (r.array().square() * s.array()).sum() - 1;
  const Eigen::Vector3d g = r + (-B - std::sqrt(B * B - 4 * A * C)) / (2 * A) * d;
  auto image = [&](double t) {
    const Eigen::Vector3d w = n.pose.w_cam_ecef_rad_s;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(-w.norm() * t, w.normalized()).toRotationMatrix() * n.pose.R_cam_from_ecef;
    const Eigen::Vector3d P = R * (g - (r + n.pose.v_ecef_m_s * t));
    return Eigen::Vector2d(-f * P.x() / P.z(), -f * P.y() / P.z());
  };
  const double dt = 1e-3;
  return (image(dt) - image(-dt)) / (2 * dt);
}

TEST(ImageQuality, LineRateResidualsAndSmearAgainstReprojection) {
  const Nadir n(1);
  const auto q = zoneQuality(n.earth, n.cam, n.pose, 0, 0, 0.0, n.matched()[0]);
  ASSERT_TRUE(q);
  const Eigen::Vector2d c = reprojectedVelocity(n, 0.0, 0.0), l = reprojectedVelocity(n, 0.0, -0.0729),
                        r = reprojectedVelocity(n, 0.0, 0.0729);
  // By hand at the centre: the pitch rate was chosen to leave V* = 0.05 m/s along the columns
  // (f (7000 / 500e3) cancelled, V*/f added), and the 1 km/s cross-track velocity gives
  // f x 1000 / 500e3 = 0.012 m/s across them.
  EXPECT_NEAR(c.x(), 0.05, 1e-6);
  EXPECT_NEAR(std::abs(c.y()), 0.012, 1e-6);
  EXPECT_NEAR(q->line_speed_m_s, c.x(), 1e-9);
  EXPECT_NEAR(q->line_rate_hz, 0.05 / 9e-6, 1e-3);  // 5555.6 lines/s at 9 um pixels
  EXPECT_NEAR(q->long_left_m_s, l.x() - c.x(), 1e-9);
  EXPECT_NEAR(q->long_right_m_s, r.x() - c.x(), 1e-9);
  EXPECT_NEAR(q->trans_max_m_s, std::max({std::abs(l.y()), std::abs(c.y()), std::abs(r.y())}), 1e-9);
  // 002 §1.2: over 128 TDI stages the transverse 0.012 m/s drifts 0.012 x 128 / 0.05 = 30.7 px.
  EXPECT_NEAR(q->smear_px, q->trans_max_m_s * 128 / 0.05, 1e-6);
  EXPECT_GT(q->smear_px, 30.0);
  EXPECT_EQ(q->verdict, SmearVerdict::Fail);
}

TEST(ImageQuality, ZonesCutTheLongitudinalResidual) {
  // 002 §4.2: the residual longitudinal IMV falls in proportion to the number of zones.
  Nadir one(1), five(5);
  // A longitudinal gradient along the array: a rate about the boresight.
  one.pose.w_cam_ecef_rad_s.z() = five.pose.w_cam_ecef_rad_s.z() = 1e-3;
  const ImageQuality q1 = imageQuality(one.earth, one.cam, one.pose, 0.0, one.matched());
  const ImageQuality q5 = imageQuality(five.earth, five.cam, five.pose, 0.0, five.matched());
  ASSERT_EQ(q1.zones.size(), 1u);
  ASSERT_EQ(q5.zones.size(), 5u);
  double long1 = std::abs(q1.zones[0].long_left_m_s), long5 = 0.0;
  for (const ZoneQuality& z : q5.zones) long5 = std::max(long5, std::abs(z.long_left_m_s));
  EXPECT_NEAR(long5 / long1, 0.2, 0.01);
  EXPECT_DOUBLE_EQ(q1.smear_max_px, q1.zones[0].smear_px);
}

TEST(ImageQuality, Verdicts) {
  EXPECT_EQ(smearVerdict(0.3), SmearVerdict::Pass);
  EXPECT_EQ(smearVerdict(0.31), SmearVerdict::Marginal);
  EXPECT_EQ(smearVerdict(0.5), SmearVerdict::Marginal);
  EXPECT_EQ(smearVerdict(0.51), SmearVerdict::Fail);
  EXPECT_STREQ(verdictName(SmearVerdict::Marginal), "marginal");
}

TEST(ImageQuality, ASightOffTheEarthMakesItIncomplete) {
  Nadir n(1);
  // Boresight to the horizon and beyond: point along +Y (tangent), the array misses.
  Eigen::Matrix3d R_ecef_from_cam;
  R_ecef_from_cam << Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0);
  n.pose.R_cam_from_ecef = R_ecef_from_cam.transpose();
  const ImageQuality q = imageQuality(n.earth, n.cam, n.pose, 0.0, n.matched());
  EXPECT_FALSE(q.complete);
  EXPECT_TRUE(std::isnan(q.smear_max_px));
  EXPECT_EQ(q.verdict, SmearVerdict::Fail);
}

}  // namespace
}  // namespace vizir
