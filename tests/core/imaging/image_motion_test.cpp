// The exact IMV of core/imaging/image_motion against numerical differentiation of the projection
// and against seed 002's eqs 3.10-3.11 and 3.14-3.18.
#include "core/imaging/image_motion.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "core/guidance/program_angles.hpp"
#include "core/math/quaternion_kinematics.hpp"

namespace vizir {
namespace {

constexpr double kF = 6.0;

// Camera at c(t) = c0 + v t in a ground frame, attitude R(t) = exp(-[w] t) R0 (constant body
// rate w relative to the ground frame), ground point M fixed: the image x(t), z(t).
FocalPoint imageAt(double t, const Eigen::Matrix3d& R0, const Eigen::Vector3d& w,
                   const Eigen::Vector3d& c0, const Eigen::Vector3d& v, const Eigen::Vector3d& m) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(-w.norm() * t, w.normalized()).toRotationMatrix() * R0;
  return projectToFocalPlane(R * (m - (c0 + v * t)), kF);
}

}  // namespace

TEST(ImageMotion, EqualsNumericalDerivativeOfTheProjection) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Matrix3d R0 = Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)))
                                   .normalized().toRotationMatrix();
    const Eigen::Vector3d w = 0.05 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d c0(u(rng) * 1e3, u(rng) * 1e3, u(rng) * 1e3);
    const Eigen::Vector3d v = 7500.0 * Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    // A ground point inside the field of view, 500-900 km away.
    const Eigen::Vector3d dir_cam = Eigen::Vector3d(0.02 * u(rng), 0.02 * u(rng), 1.0).normalized();
    const Eigen::Vector3d m = c0 + R0.transpose() * dir_cam * (7e5 + 2e5 * u(rng));
    const double h = 1e-3;
    const FocalPoint a = imageAt(-h, R0, w, c0, v, m), b = imageAt(h, R0, w, c0, v, m);
    const Eigen::Vector3d p = R0 * (m - c0);
    const ImageVelocity iv = imageVelocity(p, R0 * v, w, kF);
    EXPECT_NEAR(iv.vx_m_s, (b.x_m - a.x_m) / (2 * h), 1e-8);
    EXPECT_NEAR(iv.vz_m_s, (b.z_m - a.z_m) / (2 * h), 1e-8);
  }
}

TEST(ImageMotion, SeedEquations310And311DifferOnlyByTheCosDeltaApproximation) {
  // Same state in the seed's variables: W_xp = u_x, W_yp = -u_z, W_zp = u_y,
  // (w_T, w_K, w_P) = (w_y, w_x, -w_z), D = depth (the seed's D with cos(delta) = 1).
  const Eigen::Vector3d u(7400.0, 300.0, -120.0), w(0.004, -0.011, 0.002);
  const FocalPoint fp{0.036, -0.0729};
  const double depth = 6.2e5;
  const Eigen::Vector3d p = depth * Eigen::Vector3d(-fp.x_m / kF, -fp.z_m / kF, 1.0);
  const ImageVelocity exact = imageVelocity(p, u, w, kF);
  const ImageVelocity seed =
      seedImageVelocity(fp, depth, u.x(), -u.z(), u.y(), w.y(), w.x(), -w.z(), kF);
  EXPECT_NEAR(exact.vx_m_s, seed.vx_m_s, 1e-12);
  EXPECT_NEAR(exact.vz_m_s, seed.vz_m_s, 1e-12);
  // With the slant range in place of the depth (the seed's reading of D) they differ.
  const ImageVelocity seed_slant =
      seedImageVelocity(fp, p.norm(), u.x(), -u.z(), u.y(), w.y(), w.x(), -w.z(), kF);
  EXPECT_GT(std::abs(exact.vx_m_s - seed_slant.vx_m_s), 1e-7);
}

TEST(ImageMotion, ZeroAtATrackedPoint) {
  // A camera turning so that the ground point stays on the boresight sees it still.
  const Eigen::Vector3d p(0.0, 0.0, 6e5), u(7000.0, 500.0, 100.0);
  // Rate that cancels the translation at the centre: -w x P = u_perp  => w = (u_y, -u_x, *) / Z.
  const Eigen::Vector3d w(u.y() / p.z(), -u.x() / p.z(), 0.3);
  const ImageVelocity iv = imageVelocity(p, u, w, kF);
  EXPECT_NEAR(iv.vx_m_s, 0.0, 1e-15);
  EXPECT_NEAR(iv.vz_m_s, 0.0, 1e-15);
}

// 002 §3.2 (eqs 3.14-3.17): with the line of sight inertially fixed (w = 0) at pitch alpha and
// roll beta, psi = 0, over a flat/non-rotating ground moving along X_o at W0, the image at the
// centre moves so that d(beta)/d(alpha) = -sin(beta) cos(beta) tan(alpha): the slope of the
// integral curves tan(beta) = k cos(alpha). And the yaw of eq 3.18, tan(psi) = -sin(beta)
// tan(alpha), zeroes the transverse IMV at the centre (a13 = 0).
TEST(ImageMotion, IntegralCurvesOfSeed002Eq317AndYawOfEq318) {
  const double w0 = 7701.0, depth = 7e5;
  for (double alpha_deg : {-60.0, -25.0, 10.0, 45.0}) {
    for (double beta_deg : {-50.0, -5.0, 20.0, 65.0}) {
      const double a = alpha_deg * M_PI / 180, b = beta_deg * M_PI / 180;
      const Eigen::Matrix3d R_cam_from_orb = R_orbital_from_cam({a, b, 0.0}).transpose();
      const Eigen::Vector3d u_cam = R_cam_from_orb * Eigen::Vector3d(w0, 0, 0);
      const ImageVelocity iv =
          imageVelocity(Eigen::Vector3d(0, 0, depth), u_cam, Eigen::Vector3d::Zero(), kF);
      // Angles of the sight line change as d(alpha) = -Vx/(f cos b) dt, d(beta) = Vz/f dt.
      const double slope = -iv.vz_m_s * std::cos(b) / iv.vx_m_s;
      EXPECT_NEAR(slope, -std::sin(b) * std::cos(b) * std::tan(a), 1e-12);
      // Check the slope against the curve tan(beta) = k cos(alpha) by finite differences.
      const double k = std::tan(b) / std::cos(a), da = 1e-6;
      const double b_next = std::atan(k * std::cos(a + da));
      EXPECT_NEAR((b_next - b) / da, slope, 1e-5);
      // Eq 3.18.
      const double psi = std::atan(-std::sin(b) * std::tan(a));
      const Eigen::Matrix3d R_psi = R_orbital_from_cam({a, b, psi}).transpose();
      const ImageVelocity iv_psi = imageVelocity(Eigen::Vector3d(0, 0, depth),
                                                 R_psi * Eigen::Vector3d(w0, 0, 0),
                                                 Eigen::Vector3d::Zero(), kF);
      EXPECT_NEAR(iv_psi.vz_m_s, 0.0, 1e-12);
    }
  }
}

}  // namespace vizir
