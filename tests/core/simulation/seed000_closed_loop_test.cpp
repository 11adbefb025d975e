// Seed 000 §4: the closed loop along its route (eq 13). With l = 1000 the seed reports a
// pointing deviation under 15 m and a small IMV error; with l = 3000 the torque saturates and
// both errors grow.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/simulation/route_simulation.hpp"
#include "tests/core/simulation/seed000_case.hpp"

namespace vizir {
namespace {

RouteSimulation simulateSeed000(double l, bool check_actuators, double max_torque_N_m = 1e-3) {
  static const test::Seed000Case c1000 = test::seed000Case(1000.0);
  static const test::Seed000Case c3000 = test::seed000Case(3000.0);
  const test::Seed000Case& c = l == 1000.0 ? c1000 : c3000;
  Mission m = c.mission;
  m.spacecraft.max_torque_N_m = max_torque_N_m;
  SimulationOptions o;
  o.check_actuators = check_actuators;
  return simulateRoute(m, *c.plan, c.route(), o);
}

void print(const char* what, const RouteSimulation& s) {
  const SimFigures& f = s.figures;
  std::printf("%s: %.1f s, pointing %.3f m, IMV long %.2e trans %.2e mm/s, attitude %.3f arcsec, "
              "saturated %.3f, curvature %.2e 1/m, torque ratio %.2f\n",
              what, s.t1_s - s.t0_s, f.max_pointing_error_m, f.max_imv_long_error_m_s * 1e3,
              f.max_imv_trans_error_m_s * 1e3, f.max_attitude_error_rad * 206264.8, f.saturated_fraction,
              s.analysis.max_curvature_1_m, s.analysis.peak_torque_ratio);
}

TEST(Seed000ClosedLoop, RouteL1000IsImagedWithin15mAndSmallImvError) {
  const RouteSimulation s = simulateSeed000(1000.0, true);
  print("l = 1000", s);
  EXPECT_GT(s.t1_s - s.t0_s, 60.0);
  EXPECT_LT(s.analysis.max_curvature_1_m, 1e-6);  // 000: "the curvature does not exceed 1e-6"
  EXPECT_GT(s.analysis.max_curvature_1_m, 5e-7);
  EXPECT_EQ(s.figures.saturated_fraction, 0.0);
  EXPECT_EQ(s.figures.boresight_missed_fraction, 0.0);
  EXPECT_LT(s.figures.max_pointing_error_m, 15.0);  // the seed's claim
  EXPECT_LT(s.figures.max_imv_long_error_m_s, 0.005e-3);  // 0.01 % of V
  EXPECT_LT(s.figures.max_imv_trans_error_m_s, 0.005e-3);
  EXPECT_LT(s.analysis.peak_torque_ratio, 0.1);
  // The seed's 15 m passes a loop 300 times worse than ours: as a regression limit it is blind.
  // The measured figures (README) are those of a deterministic RK4 loop; 5 % leaves room for
  // rounding across compilers only, so a change in the controller, the reference or the
  // dynamics shows here.
  EXPECT_NEAR(s.figures.max_pointing_error_m, 0.052, 0.05 * 0.052);
  EXPECT_NEAR(s.figures.max_imv_long_error_m_s, 3.6e-7, 0.05 * 3.6e-7);
  EXPECT_NEAR(s.analysis.max_curvature_1_m, 7.1e-7, 0.05 * 7.1e-7);
}

// Our pass and window (seed000_case.hpp) need 2/3 of M0 = 1e-3 N m for l = 3000: the seed's
// saturation (its fig 12) depends on what it does not give (gains, pass). We assert the growth
// of the errors at M0 and the saturation with a weaker actuator, M0 = 0.6e-3 N m.
TEST(Seed000ClosedLoop, RouteL3000NeedsFarMoreTorqueAndBothErrorsGrow) {
  const RouteSimulation calm = simulateSeed000(1000.0, true);
  const RouteSimulation s = simulateSeed000(3000.0, true);
  print("l = 3000", s);
  EXPECT_GT(s.analysis.max_curvature_1_m, 5e-6);
  EXPECT_GT(s.analysis.peak_torque_ratio, 10.0 * calm.analysis.peak_torque_ratio);
  EXPECT_GT(s.figures.max_pointing_error_m, 10.0 * calm.figures.max_pointing_error_m);
  EXPECT_GT(s.figures.max_imv_trans_error_m_s, 10.0 * calm.figures.max_imv_trans_error_m_s);
  EXPECT_GT(s.figures.max_attitude_error_rad, 10.0 * calm.figures.max_attitude_error_rad);
}

TEST(Seed000ClosedLoop, RouteL3000SaturatesAWeakerActuatorAndTheErrorsGrowFurther) {
  const RouteSimulation strong = simulateSeed000(3000.0, true);
  const RouteSimulation weak = simulateSeed000(3000.0, false, 0.6e-3);
  print("l = 3000, M0 = 0.6e-3", weak);
  EXPECT_EQ(strong.figures.saturated_fraction, 0.0);
  EXPECT_GT(weak.figures.saturated_fraction, 0.0);
  EXPECT_GT(weak.figures.max_pointing_error_m, 3.0 * strong.figures.max_pointing_error_m);
  EXPECT_GT(std::max(weak.figures.max_imv_long_error_m_s, weak.figures.max_imv_trans_error_m_s),
            3.0 * std::max(strong.figures.max_imv_long_error_m_s, strong.figures.max_imv_trans_error_m_s));
}

TEST(Seed000ClosedLoop, ActuatorCheckRefusesTheWeakActuatorBeforeSimulatingAndNamesTheTime) {
  try {
    simulateSeed000(3000.0, true, 0.6e-3);
    FAIL() << "expected NoSolutionError";
  } catch (const NoSolutionError& e) {
    EXPECT_NE(std::string(e.what()).find("at t = "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("can never follow"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vizir
