// core/control/sampled_stability against the stability region worked out by hand from its
// model (J alpha'' = u, u_k = -(2 k_a alpha_k + k_w alpha'_k) held over T): with p = k_a T^2 / J
// and q = k_w T / J the loop matrix has trace 2 - p - q and determinant 1 + p - q, and Jury's
// conditions reduce to 0 < p < q < 2. On the edges the radius is exactly 1 (det = 1: a complex
// pair on the unit circle; q = 2: an eigenvalue -1). And a direct check: the held-input loop
// stepped with the exact double-integrator solution grows or decays as the radius says.
#include <gtest/gtest.h>

#include <cmath>

#include "core/control/sampled_stability.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

ControllerGains gains(double k_a, double k_w) { return ControllerGains{k_a, k_w}; }

TEST(SampledStability, BoundariesOfTheHandDerivedRegion) {
  const double J = 0.7, T = 0.1;
  // Edge q = 2 (k_w = 2 J / T = 14), with a small stiffness.
  EXPECT_LT(sampledLoopSpectralRadius(J, gains(0.01, 13.9), T), 1.0);
  EXPECT_GT(sampledLoopSpectralRadius(J, gains(0.01, 14.1), T), 1.0);
  EXPECT_NEAR(sampledLoopSpectralRadius(J, gains(0.01, 14.0), T), 1.0, 1e-9);
  // Edge p = q (k_a T = k_w): k_w = 0.5 -> k_a = 5.
  EXPECT_LT(sampledLoopSpectralRadius(J, gains(4.9, 0.5), T), 1.0);
  EXPECT_GT(sampledLoopSpectralRadius(J, gains(5.1, 0.5), T), 1.0);
  EXPECT_NEAR(sampledLoopSpectralRadius(J, gains(5.0, 0.5), T), 1.0, 1e-9);
  // Inside, the radius is the square root of the determinant when the pair is complex.
  const double p = 0.02 * T * T / J, q = 0.3 * T / J;
  EXPECT_NEAR(sampledLoopSpectralRadius(J, gains(0.02, 0.3), T), std::sqrt(1.0 + p - q), 1e-12);
  // No damping: marginal (det = 1 + p > 1 makes it unstable when sampled).
  EXPECT_GT(sampledLoopSpectralRadius(J, gains(0.02, 0.0), T), 1.0);
}

TEST(SampledStability, RadiusPredictsTheSteppedLoop) {
  const double J = 0.5, T = 0.25;
  for (const ControllerGains g : {gains(0.1, 0.4), gains(2.0, 1.5), gains(0.3, 4.2)}) {
    const double rho = sampledLoopSpectralRadius(J, g, T);
    double a = 1.0, w = 0.0;
    const int n = 1000;
    double norm_first = 0.0;
    for (int k = 0; k < n; ++k) {
      const double u = -(2.0 * g.k_a_N_m * a + g.k_w_N_m_s * w);
      a += w * T + 0.5 * u / J * T * T;  // exact: constant acceleration over the period
      w += u / J * T;
      if (k == n / 2 - 1) norm_first = std::hypot(a, w);
    }
    // Growth per step over the second half ~ rho (the dominant mode).
    const double measured = std::pow(std::hypot(a, w) / norm_first, 1.0 / (n / 2));
    EXPECT_NEAR(measured, rho, 0.01 * rho) << g.k_a_N_m << " " << g.k_w_N_m_s;
  }
}

TEST(SampledStability, CheckNamesTheAxisAndUsesPrincipalMoments) {
  EXPECT_NO_THROW(checkSampledLoopStable(Eigen::Vector3d(0.7, 0.6, 0.5).asDiagonal(), gains(0.02, 0.3), 0.1));
  try {
    // q = k_w T / J = 1.57, 1.83, 2.2: the third body axis is beyond q = 2.
    checkSampledLoopStable(Eigen::Vector3d(0.7, 0.6, 0.5).asDiagonal(), gains(0.02, 11.0), 0.1);
    FAIL() << "body axis 3 (J = 0.5, q = 2.2) is unstable";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("controller.period_s = 0.1"), std::string::npos) << m;
    EXPECT_NE(m.find("body axis 3"), std::string::npos) << m;
  }
  // Stable for every diagonal moment (the smallest is 0.6, q = 1.83) but not for the smallest
  // principal moment of this non-diagonal inertia (0.6 - 0.15 = 0.45: q = 2.44).
  Eigen::Matrix3d J;
  J << 0.6, 0.15, 0.0, 0.15, 0.6, 0.0, 0.0, 0.0, 0.8;
  EXPECT_LT(sampledLoopSpectralRadius(0.6, gains(0.02, 11.0), 0.1), 1.0);
  try {
    checkSampledLoopStable(J, gains(0.02, 11.0), 0.1);
    FAIL() << "the principal axis with J = 0.45 is unstable";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("principal axis"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vizir
