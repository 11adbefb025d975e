#include "core/frames/orbital_frame.hpp"

#include <gtest/gtest.h>
#include <random>

namespace vizir {
namespace {

TEST(OrbitalFrame, EquatorialProgradeAxes) {
  // r along X, v along Y: X_o = +Y (motion), Y_o = +X (radius), Z_o = -Z (minus orbit normal).
  const Eigen::Matrix3d R = R_orbital_from_frame({7e6, 0, 0}, {0, 7.5e3, 0});
  EXPECT_TRUE(R.row(0).isApprox(Eigen::RowVector3d(0, 1, 0)));
  EXPECT_TRUE(R.row(1).isApprox(Eigen::RowVector3d(1, 0, 0)));
  EXPECT_TRUE(R.row(2).isApprox(Eigen::RowVector3d(0, 0, -1)));
}

TEST(OrbitalFrame, OrthonormalRightHandedYAlongRXTowardMotion) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0, 1);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d r = 7e6 * Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    const Eigen::Vector3d v = 7.5e3 * Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    const Eigen::Matrix3d R = R_orbital_from_frame(r, v);
    EXPECT_LT((R * R.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
    EXPECT_NEAR(R.row(1).dot(r.normalized()), 1.0, 1e-14);  // Y_o along r
    EXPECT_GT(R.row(0).dot(v), 0.0);                         // X_o toward the motion
    EXPECT_NEAR(R.row(0).dot(r.cross(v)), 0.0, 1e-3);        // X_o in the orbit plane
    EXPECT_LT((R.row(2).transpose() - R.row(0).transpose().cross(R.row(1).transpose())).norm(),
              1e-14);  // Z = X x Y
    const Eigen::Quaterniond q = q_orbital_from_frame_triad(r, v);
    EXPECT_LT((q.toRotationMatrix() - R).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(OrbitalFrame, DegenerateInputThrows) {
  EXPECT_ANY_THROW(R_orbital_from_frame({7e6, 0, 0}, {1e3, 0, 0}));
  EXPECT_ANY_THROW(q_orbital_from_frame_triad({0, 0, 0}, {1e3, 0, 0}));
}

}  // namespace
}  // namespace vizir
