#include <gtest/gtest.h>

#include "core/mission/mission_json.hpp"
#include "core/simulation/sim_truth.hpp"
#include "core/telemetry/synthesizer.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

/// Mission route 1 (the orthodromic one) in the plan (whose stretches include the slews).
const RouteGuidance& routes1(const GuidancePlan& plan) {
  for (const RouteGuidance& r : plan.routes())
    if (r.route_index == 1) return r;
  throw std::runtime_error("no route 1");
}

struct SimDemo {
  Mission mission = loadMission(std::string(VIZIR_SOURCE_DIR) + "/resources/missions/demo.json");
  std::shared_ptr<const GuidancePlan> plan = GuidancePlan::compute(mission);
  std::vector<RouteSimulation> sims;
  SimDemo() {
    SimulationOptions o;
    o.output_step_s = 0.5;
    sims.push_back(simulateRoute(mission, *plan, routes1(*plan), o));
  }
};

const SimDemo& simDemo() {
  static const SimDemo d;
  return d;
}

TEST(SimulationTruth, IsTheSimulatedAttitudeAtTheRowsAndSmoothBetween) {
  const SimDemo& d = simDemo();
  const SimulationTruth truth = simulationTruth(*d.plan, d.sims);
  const std::vector<SimRow>& rows = d.sims[0].rows;
  EXPECT_DOUBLE_EQ(truth.t0_s, rows.front().loop.t_s);
  EXPECT_DOUBLE_EQ(truth.t1_s, rows.back().loop.t_s);
  double worst_mid = 0.0;
  for (size_t i = 0; i + 1 < rows.size(); i += 7) {
    const TruthSample at_row = truth.truth(rows[i].loop.t_s);
    ASSERT_TRUE(at_row.q_body_from_eci && at_row.r_v_eci);
    EXPECT_LT(at_row.q_body_from_eci->angularDistance(rows[i].loop.q_body_from_eci), 1e-12);
    EXPECT_LT((at_row.r_v_eci->first - rows[i].actual.eci.r_m).norm(), 1e-6);
    // Midway, the track agrees with the rotation by the rows' rate to second order.
    const double h = rows[i + 1].loop.t_s - rows[i].loop.t_s;
    const Eigen::Vector3d w = 0.5 * (rows[i].loop.w_body_eci_rad_s + rows[i + 1].loop.w_body_eci_rad_s);
    const Eigen::Quaterniond step(Eigen::AngleAxisd(-w.norm() * h / 2, w.normalized()));
    const Eigen::Quaterniond mid = truth.truth(rows[i].loop.t_s + h / 2).q_body_from_eci.value();
    worst_mid = std::max(worst_mid, mid.angularDistance(step * rows[i].loop.q_body_from_eci));
  }
  EXPECT_LT(worst_mid, 1e-6);  // rad; measured 1e-9 order
  EXPECT_FALSE(truth.truth(truth.t1_s + 1.0).q_body_from_eci);
  EXPECT_TRUE(truth.truth(truth.t1_s + 1.0).r_v_eci);
}

TEST(SimulationTruth, NoiseFreeTelemetryIsTheSimulation) {
  const SimDemo& d = simDemo();
  const SimulationTruth truth = simulationTruth(*d.plan, d.sims);
  SynthOptions o;
  o.t0_s = truth.t0_s;
  o.t1_s = truth.t1_s;
  o.period_s = 2.0;
  o.noise_position_m = o.noise_velocity_m_s = o.noise_attitude_arcsec = 0.0;
  const Telemetry tm = synthesizeTelemetry(truth.truth, o, std::nullopt);
  size_t checked = 0;
  for (const TelemetrySample& a : tm.samples) {
    if (!a.has_attitude) continue;
    ++checked;
    const SimRow* nearest = nullptr;
    for (const SimRow& r : d.sims[0].rows)
      if (std::abs(r.loop.t_s - a.t_s) < 1e-9) nearest = &r;
    ASSERT_NE(nearest, nullptr);  // 2 s is a multiple of the 0.5 s rows
    EXPECT_LT(a.q_body_from_eci.angularDistance(nearest->loop.q_body_from_eci), 1e-12);
  }
  EXPECT_GT(checked, 10u);
}

TEST(SimulationTruth, NeedsRows) {
  const SimDemo& d = simDemo();
  EXPECT_THROW(simulationTruth(*d.plan, {}), InputError);
}

}  // namespace
}  // namespace vizir
