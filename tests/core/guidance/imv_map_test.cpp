// vizir-cli imv-map's computation in the seed's setting (002 §5.3: elliptic orbit 350 x 700 km,
// i = 60 deg, ascending node, true anomaly 90 deg, +-70 deg grid), against the seed's figures:
// fig 5.1 (alignment, central array: longitudinal residual under 0.05 mm/s), fig 5.2
// (transverse up to ~3 mm/s), fig 5.10 (optimal, x/f = 0.006, lambda/f = 0.01215: transverse
// 0.05-0.1 mm/s over the wide psi_opt1,2 regions).
#include <gtest/gtest.h>

#include <cmath>

#include "core/earth/constants.hpp"
#include "core/guidance/alignment_law.hpp"
#include "core/guidance/optimal/imv_map.hpp"
#include "core/guidance/optimal/optimal_program.hpp"
#include "core/mission/mission_json.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

const GuidanceEnvironment& env() {
  static const Mission m =
      loadMission(std::string(VIZIR_SOURCE_DIR) + "/tests/data/valid/seed002_fig5.json");
  static const GuidanceEnvironment e(m, 0.0, 10.0);
  return e;
}

TEST(ImvMap, AlignmentMapMatchesFigs51And52) {
  ImvMapOptions o;
  o.law = MapLaw::Alignment;
  o.step_deg = 2.0;
  o.reference_array = 0;
  const auto rows = computeImvMap(env(), o);
  ASSERT_EQ(rows.size(), 71u * 71u);
  double max_long = 0, max_trans = 0;
  int valid = 0;
  for (const ImvMapRow& r : rows) {
    if (!r.valid) continue;
    ++valid;
    max_long = std::max({max_long, std::abs(r.res_left.vx_m_s), std::abs(r.res_right.vx_m_s)});
    max_trans = std::max({max_trans, std::abs(r.res_left.vz_m_s), std::abs(r.res_right.vz_m_s)});
  }
  // With yaw 0 instead of eq 3.22 (no yaw steering), the transverse residual the seed's fig 5.2
  // shows: up to a few mm/s.
  const SpacecraftSample s = env().at(0.0);
  const EdgeProblem p{&env().ellipsoid(), &env().camera(), s.ecef.r_m, s.ecef.v_m_s, 0, 0.0};
  double max_trans_yaw0 = 0;
  for (const ImvMapRow& r : rows) {
    if (!r.valid) continue;
    const Eigen::Matrix3d R = camFromEcefAtProgram(s, r.pitch_deg * kDegToRad, r.roll_deg * kDegToRad, 0.0);
    try {
      const auto fit = edgeResiduals(p, R, alignmentRate(env(), s, R, 0));
      if (fit)
        max_trans_yaw0 = std::max({max_trans_yaw0, std::abs(fit->res_left.vz_m_s), std::abs(fit->res_right.vz_m_s)});
    } catch (const NoSolutionError&) {
    }
  }
  std::printf("alignment: %d valid points, max longitudinal %.3g mm/s, max transverse %.3g mm/s "
              "(exact eq 3.22 yaw), %.3g mm/s (yaw 0)\n", valid, max_long * 1e3, max_trans * 1e3,
              max_trans_yaw0 * 1e3);
  EXPECT_GT(valid, 3000);
  EXPECT_LT(max_long, 0.05e-3);  // fig 5.1
  // Fig 5.2 shows "up to a few mm/s", which both yaws satisfy: the seed's bound cannot tell the
  // eq 3.22 yaw from none. The measured maxima can (0.51 vs 1.19 mm/s): the map is a
  // deterministic computation on a fixed grid, so 2 % is room for rounding across compilers
  // and libm only; a change of the yaw law moves them by far more.
  EXPECT_LT(max_trans, 6e-3);
  EXPECT_NEAR(max_trans, 0.51e-3, 0.02 * 0.51e-3);
  EXPECT_NEAR(max_trans_yaw0, 1.19e-3, 0.02 * 1.19e-3);
}

TEST(ImvMap, OptimalMapMatchesFig510) {
  ImvMapOptions o;
  o.law = MapLaw::Optimal;
  o.step_deg = 2.0;
  o.reference_array = 1;
  const auto rows = computeImvMap(env(), o);
  int n12 = 0, good12 = 0, n = 0;
  double max_trans = 0;
  for (const ImvMapRow& r : rows) {
    if (!r.valid) continue;
    ++n;
    const double t = std::max(std::abs(r.res_left.vz_m_s), std::abs(r.res_right.vz_m_s));
    max_trans = std::max(max_trans, t);
    if (r.zone != 0 && (r.zone == 1 ? r.analytic.opt1 : r.analytic.opt2)) {
      ++n12;
      if (t <= 0.1e-3) ++good12;
    }
  }
  std::printf("optimal: %d valid, %d in psi_opt1,2 regions with a root, %.1f%% of them <= 0.1 mm/s; "
              "max transverse %.3g mm/s\n", n, n12, 100.0 * good12 / n12, max_trans * 1e3);
  EXPECT_GT(n12, n / 4);
  EXPECT_GT(good12, 0.9 * n12);
}

TEST(ImvMap, BadOptionsAreInputErrors) {
  ImvMapOptions o;
  o.reference_array = 3;
  EXPECT_THROW(computeImvMap(env(), o), InputError);
  o.reference_array = 0;
  o.step_deg = 0.0;
  EXPECT_THROW(computeImvMap(env(), o), InputError);
}

TEST(ImvMap, ThreadCountDoesNotChangeTheMap) {
  ImvMapOptions o;
  o.grid_deg = 30;
  o.step_deg = 10;
  o.reference_array = 2;
  o.threads = 1;
  const auto a = computeImvMap(env(), o);
  o.threads = 3;
  const auto b = computeImvMap(env(), o);
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) EXPECT_EQ(imvMapCsvRow(a[k]).text(), imvMapCsvRow(b[k]).text());
}

}  // namespace
}  // namespace vizir
