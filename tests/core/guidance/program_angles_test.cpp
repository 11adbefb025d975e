#include "core/guidance/program_angles.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

namespace vizir {

TEST(ProgramAngles, SeedMatrixIsThePitchRollYawProduct) {
  // A^T = A_psi A_beta A_alpha (002 eq 3.1): A_alpha about z, A_beta about x, A_psi about y.
  const ProgramAngles g{0.3, -0.4, 0.7};
  const Eigen::Matrix3d A_alpha = Eigen::AngleAxisd(g.pitch_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d A_beta = Eigen::AngleAxisd(g.roll_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d A_psi = Eigen::AngleAxisd(g.yaw_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_TRUE(seedProgramMatrix(g).isApprox(A_alpha * A_beta * A_psi, 1e-14));
}

TEST(ProgramAngles, ZeroAnglesLookAtNadirAndFlyAlongX) {
  const Eigen::Matrix3d R = R_orbital_from_cam({});
  EXPECT_TRUE((R * Eigen::Vector3d::UnitZ()).isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_TRUE((R * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
}

TEST(ProgramAngles, PositiveRollLooksLeftOfTheFlightPositivePitchForward) {
  // Left of the flight is the orbit normal r x v = -Z_o (002 §4.2: beta = +45 deg looks left).
  const Eigen::Vector3d bore_roll = R_orbital_from_cam({0.0, 0.5, 0.0}) * Eigen::Vector3d::UnitZ();
  EXPECT_LT(bore_roll.z(), 0.0);
  const Eigen::Vector3d bore_pitch = R_orbital_from_cam({0.5, 0.0, 0.0}) * Eigen::Vector3d::UnitZ();
  EXPECT_GT(bore_pitch.x(), 0.0);
}

TEST(ProgramAngles, RoundTrip) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ang(-3.0, 3.0), roll(-1.5, 1.5);
  for (int i = 0; i < 500; ++i) {
    const ProgramAngles g{ang(rng), roll(rng), ang(rng)};
    const ProgramAngles back = programAnglesFrom(R_orbital_from_cam(g));
    EXPECT_NEAR(back.pitch_rad, g.pitch_rad, 1e-9);
    EXPECT_NEAR(back.roll_rad, g.roll_rad, 1e-9);
    EXPECT_NEAR(back.yaw_rad, g.yaw_rad, 1e-9);
  }
}

}  // namespace vizir
