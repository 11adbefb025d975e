// Seed 002 §5: the analytic optimal program against the exact optimum of eq 5.1, and the OCR
// traps of doc/models.md §12 settled numerically. Setting: the seed's example (§5.3), elliptic
// orbit 350 x 700 km, i = 60 deg, at the ascending node with true anomaly 90 deg.
#include <gtest/gtest.h>

#include <cmath>

#include "core/earth/constants.hpp"
#include "core/guidance/alignment_law.hpp"
#include "core/guidance/optimal/optimal_program.hpp"
#include "core/mission/mission_json.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

struct Seed002 {
  Mission mission =
      loadMission(std::string(VIZIR_SOURCE_DIR) + "/tests/data/valid/seed002_fig5.json");
  GuidanceEnvironment env{mission, 0.0, 200.0};
  SpacecraftSample s = env.at(0.0);
};

const Seed002& seed() {
  static const Seed002 s;
  return s;
}

EdgeProblem problem(int array) {
  return {&seed().env.ellipsoid(), &seed().env.camera(), seed().s.ecef.r_m, seed().s.ecef.v_m_s,
          array, 0.0};
}

SeedScanGeometry geometry(double a_deg, double b_deg, int array) {
  const auto g = seedGeometryAt(seed().env, seed().s, a_deg * kDegToRad, b_deg * kDegToRad, array);
  EXPECT_TRUE(g);
  return *g;
}

const double kAngles[][2] = {{-40, -30}, {-20, 35}, {10, -15}, {30, 40}, {45, -5}, {-5, 50}};

TEST(SeedOptimum, Eq516IsTheBracketOf513AndEq517ItsDerivative) {
  for (const auto& ab : kAngles) {
    const SeedScanGeometry g = geometry(ab[0], ab[1], 2);
    const double rho = g.D20() / g.r_m;
    for (double psi : {-1.2, -0.4, 0.1, 0.7, 1.3}) {
      EXPECT_NEAR(seedEq516(g, psi), seedTransverseBracket(g, psi) * rho, 1e-9);
      const double h = 1e-5;
      const double d = (seedEq516(g, psi + h) - seedEq516(g, psi - h)) / (2 * h);
      EXPECT_NEAR(seedEq517(g, psi), d, 1e-6 * (1 + std::abs(d)));
    }
  }
}

TEST(SeedOptimum, BCoefficientsReproduceEqs516And517) {
  // Eq 5.19 is 2 (5.16) / cos^2 psi and eq 5.20 is (5.17) / cos^2 psi written with 5.18's b's;
  // the claimed identities b1 = b10 - b4 and b2 = b5 hold.
  for (const auto& ab : kAngles) {
    const SeedScanGeometry g = geometry(ab[0], ab[1], 2);
    const auto b = seedB(g);
    EXPECT_NEAR(b[1], b[10] - b[4], 1e-9);
    EXPECT_NEAR(b[2], b[5], 1e-12);
    for (double psi : {-1.2, -0.4, 0.1, 0.7, 1.3}) {
      const double c2 = std::cos(psi) * std::cos(psi), t = std::tan(psi);
      EXPECT_NEAR(seedEq519(g, t), 2 * seedEq516(g, psi) / c2, 1e-6 * (1 + std::abs(seedEq519(g, t))));
      EXPECT_NEAR(seedEq520(g, t), seedEq517(g, psi) / c2, 1e-6 * (1 + std::abs(seedEq520(g, t))));
      // The seed's sqrt(1 + tan^2) = 1/cos holds on cos > 0 only: the other branch flips it.
      const double psi2 = psi + kPi;
      EXPECT_NEAR(seedEq519(g, t, -1.0), 2 * seedEq516(g, psi2) / c2,
                  1e-6 * (1 + std::abs(seedEq519(g, t, -1.0))));
    }
  }
}

TEST(SeedOptimum, CentralRootsSolveTheCentralEquations) {
  for (const auto& ab : kAngles) {
    SeedScanGeometry g = geometry(ab[0], ab[1], 0);
    const SeedYawRoots r = seedOptimalYaw(g);
    EXPECT_NEAR(seedEq517(g, r.bar0), 0.0, 1e-9);
    if (r.bar1) { EXPECT_NEAR(seedEq516(g, *r.bar1), 0.0, 1e-8); }
    if (r.bar2) { EXPECT_NEAR(seedEq516(g, *r.bar2), 0.0, 1e-8); }
    EXPECT_DOUBLE_EQ(r.opt0, r.bar0);  // x = z = 0: no correction
  }
}

TEST(SeedOptimum, OffCentreCorrectionsAreSecondOrderWithTheDerivedA) {
  // For the off-centre array (x/f = z/f = 0.006) the corrected roots solve the full eqs 5.16 /
  // 5.17 far better than the central ones; A read as printed in 5.30, "(b8 - 2 b9) D20/r", does
  // worse than the derivation's "(b8 - 2 b9 D20/r)" wherever b9 matters.
  double worst_ratio = 0.0, printed_better = 0;
  int n12 = 0;
  for (const auto& ab : kAngles) {
    const SeedScanGeometry g = geometry(ab[0], ab[1], 2);
    const SeedYawRoots d = seedOptimalYaw(g, SeedAForm::Derived);
    const SeedYawRoots p = seedOptimalYaw(g, SeedAForm::Printed);
    EXPECT_LT(std::abs(seedEq517(g, d.opt0)), 0.1 * std::abs(seedEq517(g, d.bar0)) + 1e-9);
    for (auto [bar, opt, opt_p] : {std::tuple{d.bar1, d.opt1, p.opt1}, std::tuple{d.bar2, d.opt2, p.opt2}}) {
      if (!bar) continue;
      ++n12;
      const double e_bar = std::abs(seedEq516(g, *bar)), e_opt = std::abs(seedEq516(g, *opt));
      worst_ratio = std::max(worst_ratio, e_opt / e_bar);
      if (std::abs(seedEq516(g, *opt_p)) < e_opt) ++printed_better;
    }
  }
  EXPECT_GE(n12, 4);
  EXPECT_LT(worst_ratio, 0.1);
  EXPECT_EQ(printed_better, 0);
}

TEST(SeedOptimum, ExactRatesZeroTheLongitudinalResidualsAndMatchEq510) {
  // The least-squares rate of eq 5.1 on the exact IMV makes both longitudinal residuals vanish
  // (002 §5.2.2), and agrees with eqs 5.7-5.10 to first order. The sign of w_P checks the edge
  // labels: the derivation's (left edge at z - lambda) gives the exact rate's sign; (5.2)'s
  // swapped labels would flip it.
  for (int array : {0, 2}) {
    for (const auto& ab : kAngles) {
      const SeedScanGeometry g = geometry(ab[0], ab[1], array);
      for (double psi : {-0.3, 0.0, 0.4}) {
        const Eigen::Matrix3d R = camFromEcefAtProgram(seed().s, g.alpha_rad, g.beta_rad, psi);
        const auto fit = edgeOptimalRate(problem(array), R);
        ASSERT_TRUE(fit);
        // Exactly zero for the central array; to second order (x z / f couples the pairs) for
        // the off-centre one: measured 2e-8 m/s.
        const double tol = array == 0 ? 1e-9 : 1e-7;
        EXPECT_LT(std::abs(fit->res_left.vx_m_s), tol);
        EXPECT_LT(std::abs(fit->res_right.vx_m_s), tol);
        const Eigen::Vector3d w_seed =
            seedOptimalRates(g, psi, seed().env.camera().image_speed_m_s / 6.0).cam();
        const Eigen::Vector3d& w = fit->w_cam_ecef_rad_s;
        EXPECT_LT((w - w_seed).norm(), 0.03 * w.norm()) << ab[0] << " " << ab[1] << " " << psi;
        if (std::abs(w.z()) > 1e-5) {
          EXPECT_GT(w.z() * w_seed.z(), 0.0);
          EXPECT_NEAR(w_seed.z(), w.z(), 0.05 * std::abs(w.z()));
        }
      }
    }
  }
}

TEST(SeedOptimum, CentralArrayRatesAreTheAlignmentRates) {
  // Eq 5.11 = eq 4.7: for the central array the optimal rates are the alignment law's.
  for (const auto& ab : kAngles) {
    const Eigen::Matrix3d R = camFromEcefAtProgram(seed().s, ab[0] * kDegToRad, ab[1] * kDegToRad, 0.2);
    const Eigen::Vector3d w_align = alignmentRate(seed().env, seed().s, R, 0);
    const auto fit = edgeOptimalRate(problem(0), R);
    ASSERT_TRUE(fit);
    EXPECT_LT((fit->w_cam_ecef_rad_s - w_align).norm(), 1e-3 * w_align.norm());
  }
}

TEST(SeedOptimum, AnalyticYawAgreesWithTheExactOptimum) {
  // The seed keeps first-order terms in x/f, z/f, lambda/f and takes cos(delta) = 1 over a
  // local sphere: its roots land within ~1 deg of the exact optimum (measured 1.2 deg worst,
  // off-centre array x/f = z/f = 0.006), the exact residual there being what the seed
  // promises (rms over the edges <= 0.17 mm/s at these points, ~0 where psi_1,2 exist).
  double worst_deg = 0.0;
  for (const auto& ab : kAngles) {
    const auto p = optimalProgramAt(seed().env, seed().s, ab[0] * kDegToRad, ab[1] * kDegToRad, 2);
    ASSERT_TRUE(p);
    const std::optional<double> roots[3] = {p->analytic.opt0, p->analytic.opt1, p->analytic.opt2};
    ASSERT_TRUE(roots[p->root]);
    worst_deg = std::max(worst_deg, std::abs(*roots[p->root] - p->yaw_rad) * kRadToDeg);
    EXPECT_LT(std::sqrt(p->fit.J / 4), 0.2e-3);
  }
  std::printf("worst analytic - exact optimal yaw: %.3g deg\n", worst_deg);
  EXPECT_LT(worst_deg, 1.5);
}

TEST(SeedOptimum, OptimalIsNoWorseThanAlignmentOnAPitchRollGrid) {
  int n = 0;
  double worst_align = 0.0, worst_opt = 0.0;
  for (int array : {0, 1, 2})
    for (double a = -60; a <= 60; a += 10)
      for (double b = -60; b <= 60; b += 10) {
        const double ar = a * kDegToRad, br = b * kDegToRad;
        const auto opt = optimalProgramAt(seed().env, seed().s, ar, br, array);
        if (!opt) continue;
        std::optional<EdgeFit> align;
        try {
          const Eigen::Matrix3d R =
              trackStartAttitude(seed().env, seed().s, ar, br, std::nullopt).toRotationMatrix();
          align = edgeResiduals(problem(array), R, alignmentRate(seed().env, seed().s, R, array));
        } catch (const NoSolutionError&) {
        }
        if (!align) continue;  // the alignment law's centre or edge sight misses
        EXPECT_LE(opt->fit.J, align->J * (1 + 1e-9) + 1e-20) << a << " " << b << " " << array;
        worst_align = std::max(worst_align, std::sqrt(align->J / 2));
        worst_opt = std::max(worst_opt, std::sqrt(opt->fit.J / 2));
        ++n;
      }
  std::printf("%d points: worst rms edge residual alignment %.3g mm/s, optimal %.3g mm/s\n", n,
              worst_align * 1e3, worst_opt * 1e3);
  EXPECT_GT(n, 300);
}

TEST(SeedOptimum, RootZonesOfFig56) {
  EXPECT_EQ(seedRootZone(40, 0), 0);
  EXPECT_EQ(seedRootZone(-40, 0), 0);
  EXPECT_EQ(seedRootZone(40, 46), 0);
  EXPECT_EQ(seedRootZone(40, 48), 2);
  EXPECT_EQ(seedRootZone(0, -10), 1);   // alpha = 0: psi_opt1 for beta < 0
  EXPECT_EQ(seedRootZone(0, 10), 2);    // psi_opt2 for beta > 0
  EXPECT_EQ(seedRootZone(4, 22), 2);    // below the line through (5, 22.5)
  EXPECT_EQ(seedRootZone(6, 22), 0);
  EXPECT_EQ(seedRootZone(85, 0), 2);  // outside the ellipse, beta = 0 counts as the right side
}

}  // namespace
}  // namespace vizir
