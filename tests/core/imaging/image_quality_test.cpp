// Per-zone image quality (002 §1.2, §4.2): line rate matched at each zone's centre, residuals
// at its edges, smear over the TDI time, verdict.
#include <gtest/gtest.h>

#include <cmath>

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

TEST(ImageQuality, LineRateAndSmearFollowTheDefinitions) {
  const Nadir n(1);
  const auto q = zoneQuality(n.earth, n.cam, n.pose, 0, 0, 0.0, n.matched()[0]);
  ASSERT_TRUE(q);
  const auto c = imvAt(n.earth, n.pose, {0, 0}, n.cam.focal_length_m, 0.0);
  const auto l = imvAt(n.earth, n.pose, {0, -0.0729}, n.cam.focal_length_m, 0.0);
  EXPECT_DOUBLE_EQ(q->line_speed_m_s, c->vx_m_s);
  EXPECT_DOUBLE_EQ(q->line_rate_hz, c->vx_m_s / 9e-6);
  EXPECT_DOUBLE_EQ(q->long_left_m_s, l->vx_m_s - c->vx_m_s);
  const double worst = std::max({std::abs(q->long_left_m_s), std::abs(q->long_right_m_s), q->trans_max_m_s});
  EXPECT_NEAR(q->smear_px, worst * 128 / c->vx_m_s, 1e-12);
  EXPECT_EQ(q->verdict, smearVerdict(q->smear_px));
  // The cross-track velocity (1 km/s) smears the image across the columns: transverse residual.
  EXPECT_GT(q->trans_max_m_s, 1e-3);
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
